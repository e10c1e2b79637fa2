#include "nn/backbone.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace supple {
namespace {

TEST(Backbone, OutputShapesAndDeepSupervision) {
  torch::manual_seed(0);
  nn::BackboneOptions o;
  o.in_channels = 3;
  o.out_channels = 15;
  nn::Backbone net(o);
  const auto [out, aux] = net->forward(torch::randn({2, 3, 128, 128}));
  EXPECT_EQ(out.sizes(), (std::vector<long>{2, 15, 128, 128}));
  EXPECT_EQ(aux.sizes(), (std::vector<long>{2, 15, 64, 64}));
  std::size_t params = 0;
  for (const auto& p : net->parameters()) params += p.numel();
  EXPECT_LT(params, 2'000'000u);  // small enough to ship: a few MB
}

TEST(Backbone, CircularPaddingWrapsAround) {
  // a shift by whole pixels along either axis commutes with a network that pads circularly
  // everywhere and has stride-2 stages... up to the 32-pixel period of the strides
  torch::manual_seed(1);
  nn::Backbone net(nn::BackboneOptions{});
  net->eval();
  torch::NoGradGuard g;
  const torch::Tensor x = torch::randn({1, 3, 64, 64});
  const torch::Tensor a = net->forward(torch::roll(x, {32}, {2})).first;
  const torch::Tensor b = torch::roll(net->forward(x).first, {32}, {2});
  EXPECT_LT((a - b).abs().max().item<double>(), 1e-4);
}

}  // namespace
}  // namespace supple
