#pragma once
// NumPy .npy (format 1.0) encoding of float32 image stacks.
#include <string>

#include "core/image_stack.h"

namespace supple {

/// Bytes of a little-endian float32 C-order array of shape (channels, rows, cols).
std::string encode_npy(const ImageStack& images);

/// Parses bytes produced by encode_npy (float32, C order, 3 dimensions). Throws InputError
/// naming `name` when the data is not such an array.
ImageStack decode_npy(const std::string& bytes, const std::string& name);

}  // namespace supple
