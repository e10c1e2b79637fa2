#pragma once
// Average pooling of image stacks: the networks see P_rsc (Ha x Wa) pooled to the heatmap size.
#include "core/image_stack.h"

namespace supple {

/// Average-pools every channel by an integer factor. Throws InvalidArgument unless rows and
/// cols divide by it.
ImageStack average_pool(const ImageStack& image, int factor);

}  // namespace supple
