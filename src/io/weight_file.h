#pragma once
// Network weights as safetensors (https://github.com/huggingface/safetensors): an 8-byte
// little-endian header length N, N bytes of JSON naming each tensor's dtype, shape and byte range
// ({"conv.weight": {"dtype": "F32", "shape": [8, 3, 3, 3], "data_offsets": [0, 864]}, ...}),
// then the little-endian data. Only F32 tensors. Plain data, no code: a weight file is read
// without running anything it holds, and every range is checked before it is copied.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace supple {

/// One tensor: C-order values of `shape`.
struct NamedArray {
  std::string name;
  std::vector<std::int64_t> shape;
  std::vector<float> values;
};

constexpr std::size_t kMaxWeightHeaderBytes = 1u << 20;  ///< the JSON header
constexpr std::size_t kMaxWeightTensors = 4096;
constexpr int kMaxWeightRank = 8;

/// Bytes of a safetensors file holding `arrays` (names sorted, data in that order). Throws
/// InvalidArgument for a duplicate or empty name or values that do not fill their shape.
std::string encode_weight_file(const std::vector<NamedArray>& arrays);

/// Parses safetensors bytes; arrays sorted by name. Throws InputError naming `name` for: fewer
/// than 8 bytes, a header length past the end or over kMaxWeightHeaderBytes, invalid JSON, an
/// entry that is not {dtype "F32", shape of at most kMaxWeightRank non-negative sizes,
/// data_offsets [begin, end]}, a byte range that does not match its shape, lies outside the data
/// or overlaps another, data the ranges do not cover exactly, more than kMaxWeightTensors
/// tensors, a non-finite value.
std::vector<NamedArray> decode_weight_file(const std::string& bytes, const std::string& name);

/// decode_weight_file of a file; InputError naming it when it is missing.
std::vector<NamedArray> read_weight_file(const std::filesystem::path& path);

/// Writes encode_weight_file(arrays) atomically (temporary name, then rename).
void write_weight_file(const std::filesystem::path& path, const std::vector<NamedArray>& arrays);

}  // namespace supple
