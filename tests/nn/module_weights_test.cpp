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

}  // namespace
}  // namespace supple
