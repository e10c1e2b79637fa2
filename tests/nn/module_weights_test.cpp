#include "nn/module_weights.h"

#include <gtest/gtest.h>

#include "../test_files.h"
#include "io/weight_file.h"
#include "nn/backbone.h"

namespace supple {
namespace {

TEST(ModuleWeights, SaveLoadGivesIdenticalOutputs) {
  test::TempDir dir;
  torch::manual_seed(2);
  nn::Backbone a(nn::BackboneOptions{}), b(nn::BackboneOptions{});
  const auto path = dir.path() / "net.safetensors";
  nn::save_module_weights(*a, path);
  nn::load_module_weights(*b, path);
  a->eval();
  b->eval();
  torch::NoGradGuard g;
  const torch::Tensor x = torch::randn({1, 3, 64, 64});
  EXPECT_TRUE(torch::equal(a->forward(x).first, b->forward(x).first));
  // one named tensor per parameter, with its shape
  const std::vector<NamedArray> arrays = read_weight_file(path);
  EXPECT_EQ(arrays.size(), a->named_parameters(true).size());
  EXPECT_EQ(arrays.front().shape.size(), std::size_t(a->named_parameters(true)[arrays.front().name].dim()));
}

TEST(ModuleWeights, RejectsWeightsOfAnotherArchitecture) {
  test::TempDir dir;
  nn::BackboneOptions wide;
  wide.widths = {16, 32, 48, 64, 96, 128};
  nn::Backbone a(nn::BackboneOptions{}), other(wide);
  const auto path = dir.path() / "net.safetensors";
  nn::save_module_weights(*other, path);
  test::expect_input_error([&] { nn::load_module_weights(*a, path); }, path.string(), "another shape");
  // a tensor missing, and one too many
  nn::save_module_weights(*a, path);
  std::vector<NamedArray> arrays = read_weight_file(path);
  const std::vector<NamedArray> full = arrays;
  arrays.pop_back();
  write_weight_file(path, arrays);
  test::expect_input_error([&] { nn::load_module_weights(*a, path); }, path.string(), "lacks the model's tensor");
  arrays = full;
  arrays.push_back({"extra.weight", {1}, {0.0f}});
  write_weight_file(path, arrays);
  test::expect_input_error([&] { nn::load_module_weights(*a, path); }, path.string(), "the model lacks");
  // the matching subset is what a warm start copies
  EXPECT_EQ(nn::copy_matching_weights(*a, path), int(full.size()));
  const int fitting = nn::copy_matching_weights(*other, path);  // the stems agree, the rest not
  EXPECT_GT(fitting, 0);
  EXPECT_LT(fitting, int(full.size()));
}

// A layout that gained joints at its end: with grow_outputs the output layers' first channels
// come from the smaller model and the new ones keep their initialisation; without it they are
// left alone, as a shape mismatch.
TEST(ModuleWeights, GrowingOutputsFillTheFirstChannels) {
  test::TempDir dir;
  nn::BackboneOptions small_o, big_o;
  small_o.out_channels = 6;
  big_o.out_channels = 9;
  torch::manual_seed(3);
  nn::Backbone small(small_o), big(big_o), plain(big_o);
  const auto path = dir.path() / "small.safetensors";
  nn::save_module_weights(*small, path);
  const int same = nn::copy_matching_weights(*plain, path);
  const torch::Tensor before = big->named_parameters(true)["head_b.weight"].clone();
  EXPECT_GT(nn::copy_matching_weights(*big, path, true), same);
  int grown = 0;
  for (const auto& p : small->named_parameters(true)) {
    const torch::Tensor& b = big->named_parameters(true)[p.key()];
    if (b.sizes() == p.value().sizes()) continue;
    ++grown;
    EXPECT_TRUE(torch::equal(b.narrow(0, 0, p.value().size(0)), p.value())) << p.key();
  }
  EXPECT_GE(grown, 2);  // full- and half-resolution outputs: weights and biases
  const torch::Tensor after = big->named_parameters(true)["head_b.weight"];
  EXPECT_TRUE(torch::equal(after.narrow(0, 6, 3), before.narrow(0, 6, 3)));
}

}  // namespace
}  // namespace supple
