#include "nn/backbone.h"

namespace supple::nn {

namespace {

torch::nn::Conv2d conv(int in, int out, int k, int stride = 1, int dilation = 1) {
  return torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, k)
                               .stride(stride)
                               .padding(dilation * (k / 2))
                               .dilation(dilation)
                               .padding_mode(torch::kCircular));
}

torch::Tensor lrelu(const torch::Tensor& x) { return torch::leaky_relu(x, 0.1); }

/// conv-lrelu-conv plus a (strided 1x1) shortcut, then lrelu.
class ResBlockImpl : public torch::nn::Module {
 public:
  ResBlockImpl(int in, int out, int stride) {
    c1_ = register_module("c1", conv(in, out, 3, stride));
    c2_ = register_module("c2", conv(out, out, 3));
    if (in != out || stride != 1)
      skip_ = register_module("skip", torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, 1).stride(stride)));
  }
  torch::Tensor forward(const torch::Tensor& x) {
    const torch::Tensor s = skip_ ? skip_(x) : x;
    return lrelu(c2_(lrelu(c1_(x))) + s);
  }

 private:
  torch::nn::Conv2d c1_{nullptr}, c2_{nullptr}, skip_{nullptr};
};
TORCH_MODULE(ResBlock);

torch::Tensor up2(const torch::Tensor& x) {
  return torch::nn::functional::interpolate(
      x, torch::nn::functional::InterpolateFuncOptions().scale_factor(std::vector<double>{2, 2}).mode(torch::kNearest));
}

}  // namespace

BackboneImpl::BackboneImpl(const BackboneOptions& o) : options_(o) {
  TORCH_CHECK(o.widths.size() == 6, "Backbone: widths must list the stem and 5 encoder levels");
  const auto& w = o.widths;
  stem_a_ = register_module("stem_a", conv(o.in_channels, w[0] / 2, 3));
  stem_b_ = register_module("stem_b", conv(o.in_channels, w[0] - w[0] / 2, 3, 1, 2));
  encoder_ = register_module("encoder", torch::nn::ModuleList());
  for (int k = 1; k <= 5; ++k) encoder_->push_back(ResBlock(w[k - 1], w[k], 2));
  decoder_ = register_module("decoder", torch::nn::ModuleList());
  // decoder level k upsamples and joins encoder level 4 - k (resolutions H/16 ... H/2)
  int prev = w[5];
  for (int k = 0; k < 4; ++k) {
    const int skip = w[4 - k];
    decoder_->push_back(ResBlock(prev + skip, skip, 1));
    prev = skip;
  }
  aux_head_ = register_module("aux_head", torch::nn::Conv2d(torch::nn::Conv2dOptions(prev, o.out_channels, 1)));
  head_a_ = register_module("head_a", conv(prev + w[0], w[0], 3));
  head_b_ = register_module("head_b", torch::nn::Conv2d(torch::nn::Conv2dOptions(w[0], o.out_channels, 1)));
}

std::pair<torch::Tensor, torch::Tensor> BackboneImpl::forward(torch::Tensor x) {
  const torch::Tensor stem = lrelu(torch::cat({stem_a_(x), stem_b_(x)}, 1));
  std::vector<torch::Tensor> enc = {stem};
  for (const auto& m : *encoder_) enc.push_back(m->as<ResBlockImpl>()->forward(enc.back()));
  torch::Tensor y = enc[5];
  for (int k = 0; k < 4; ++k) y = decoder_[k]->as<ResBlockImpl>()->forward(torch::cat({up2(y), enc[4 - k]}, 1));
  const torch::Tensor aux = aux_head_(y);
  const torch::Tensor out = head_b_(lrelu(head_a_(torch::cat({up2(y), stem}, 1))));
  return {out, aux};
}

void to_channels_last(torch::nn::Module& module) {
  torch::NoGradGuard guard;
  for (auto& p : module.parameters())
    if (p.dim() == 4) p.set_data(p.contiguous(torch::MemoryFormat::ChannelsLast));
}

}  // namespace supple::nn
