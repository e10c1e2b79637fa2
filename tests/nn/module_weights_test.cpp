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

// A model of another joint layout: with a row map the output layers' channels come from the
// saved model's rows it names (here its two maps swapped, then a new one), the rest keeps its
// initialisation; without it the output layers are left alone, as a shape mismatch.
TEST(ModuleWeights, OutputRowsComeFromTheNamedRows) {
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
  // the big model's map 0 is the small one's map 1, its map 1 the small one's map 0, map 2 new
  const nn::OutputRows remap{nn::BackboneImpl::output_layers(), {3, 4, 5, 0, 1, 2, -1, -1, -1}};
  EXPECT_EQ(nn::copy_matching_weights(*big, path, &remap), same + 4);  // weights and biases of both outputs
  for (const std::string layer : {"head_b.", "aux_head."}) {
    for (const std::string t : {"weight", "bias"}) {
      const torch::Tensor from = small->named_parameters(true)[layer + t], to = big->named_parameters(true)[layer + t];
      EXPECT_TRUE(torch::equal(to.narrow(0, 0, 3), from.narrow(0, 3, 3))) << layer + t;
      EXPECT_TRUE(torch::equal(to.narrow(0, 3, 3), from.narrow(0, 0, 3))) << layer + t;
    }
  }
  const torch::Tensor after = big->named_parameters(true)["head_b.weight"];
  EXPECT_TRUE(torch::equal(after.narrow(0, 6, 3), before.narrow(0, 6, 3)));
  // a hidden layer of the same first size as the outputs is never remapped: only the named layers
  nn::BackboneOptions wide = small_o;
  wide.out_channels = small_o.widths[0];
  nn::Backbone w1(wide), w2(wide);
  const auto wpath = dir.path() / "wide.safetensors";
  nn::save_module_weights(*w1, wpath);
  std::vector<int> reversed(std::size_t(wide.out_channels));
  for (std::size_t c = 0; c < reversed.size(); ++c) reversed[c] = int(reversed.size() - 1 - c);
  const nn::OutputRows flip{nn::BackboneImpl::output_layers(), reversed};
  nn::copy_matching_weights(*w2, wpath, &flip);
  for (const auto& p : w1->named_parameters(true)) {
    const bool output = p.key().rfind("head_b.", 0) == 0 || p.key().rfind("aux_head.", 0) == 0;
    const torch::Tensor& q = w2->named_parameters(true)[p.key()];
    if (output) EXPECT_TRUE(torch::equal(q, p.value().flip({0}))) << p.key();
    else EXPECT_TRUE(torch::equal(q, p.value())) << p.key();
  }
}

}  // namespace
}  // namespace supple
