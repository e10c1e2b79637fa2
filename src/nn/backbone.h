#pragma once
// The fully convolutional backbone shared by LocNet, DiffEraser, DiffFilter and DiffMounter
// (DESIGN 7, paper Figs. 5-6): two parallel input convolutions (dilation 1 and 2), concatenated;
// an encoder of 5 residual blocks that halve the resolution; a decoder of 4 residual blocks with
// up-sampling and encoder skips; a full-resolution head. Leaky ReLU everywhere except the
// outputs; circular padding everywhere (phi wraps). The only module that includes torch.
#include <torch/torch.h>

#include <string>
#include <vector>

namespace supple::nn {

struct BackboneOptions {
  int in_channels = 3;
  int out_channels = 3;
  std::vector<int> widths = {16, 24, 32, 48, 64, 96};  ///< stem, then the 5 encoder levels
};

/// Forward: x [N, in, H, W] (H, W divisible by 32) -> {out [N, out, H, W], aux [N, out, H/2, W/2]};
/// aux is the decoder's penultimate output, supervised too (deep supervision).
class BackboneImpl : public torch::nn::Module {
 public:
  explicit BackboneImpl(const BackboneOptions& options);
  std::pair<torch::Tensor, torch::Tensor> forward(torch::Tensor x);
  const BackboneOptions& options() const { return options_; }
  /// The parameter-name prefixes of the two output convolutions (`aux_head.`, `head_b.`): the
  /// only layers with one row per output channel (per map).
  static std::vector<std::string> output_layers() { return {"aux_head.", "head_b."}; }

 private:
  BackboneOptions options_;
  torch::nn::Conv2d stem_a_{nullptr}, stem_b_{nullptr};
  torch::nn::ModuleList encoder_, decoder_;
  torch::nn::Conv2d aux_head_{nullptr}, head_a_{nullptr}, head_b_{nullptr};
};
TORCH_MODULE(Backbone);

/// Converts every 4-D parameter to channels_last (about 3-4x faster convolutions on CPU).
void to_channels_last(torch::nn::Module& module);

}  // namespace supple::nn
