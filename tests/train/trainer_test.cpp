#include "train/trainer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/errors.h"
#include "io/weight_file.h"
#include "nn/torch_networks.h"
#include "profile/zoom_view.h"
#include "train/training_sample.h"

namespace supple {
namespace {

const std::filesystem::path kMakeHuman = std::filesystem::path(SUPPLE_SOURCE_DIR) / ".." / "shared" / "makehuman";

ImageStack group(const ImageStack& s, int g) {
  ImageStack one(3, s.rows, s.cols);
  std::copy_n(s.data.begin() + std::size_t(3 * g) * s.rows * s.cols, one.data.size(), one.data.begin());
  return one;
}

TEST(TrainingSample, LocNetTargetsHoldRootAndBranchJoints) {
  const ShapeSource source(Category::quadruped, kMakeHuman);
  const CategoryLayout layout = category_layout(Category::quadruped);
  const NetSample s = make_net_sample(Module::locnet, &source, layout, 5);
  EXPECT_EQ(s.input.channels, 3);
  EXPECT_EQ(s.input.rows, 128);
  EXPECT_EQ(s.target.channels, 3 * layout.num_branches());
  EXPECT_LT(s.joint.rho, 1.0 / 1.1 + 1e-9);
  for (int b = 0; b < layout.num_branches(); ++b) {  // the root plus the branch's joints
    const int peaks = count_peaks(group(s.target, b));
    EXPECT_GE(peaks, 2) << layout.branches[b].name;
    EXPECT_LE(peaks, int(layout.branches[b].joints.size()) + 1) << layout.branches[b].name;
  }
  EXPECT_EQ(make_net_sample(Module::locnet, &source, layout, 5).input.data, s.input.data);  // deterministic
}

TEST(TrainingSample, AssemblyModulesHaveTheirChannelsAndTargets) {
  const ShapeSource source(Category::quadruped, kMakeHuman);
  const CategoryLayout layout = category_layout(Category::quadruped);
  int zero_targets = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const NetSample e = make_net_sample(Module::eraser, nullptr, layout, seed);
    EXPECT_EQ(e.input.channels, 6);
    // the erased map has one peak fewer than the full one (or both are empty)
    const int before = count_peaks(group(e.input, 1)), after = count_peaks(e.target);
    if (before > 0) {
      EXPECT_LE(after, before - 1);
    }
    const NetSample f = make_net_sample(Module::filter, &source, layout, seed);
    EXPECT_EQ(f.input.channels, 9);
    EXPECT_EQ(f.target.channels, 3);
    if (f.has_joint) EXPECT_EQ(count_peaks(f.target), 1);
    else zero_targets += *std::max_element(f.target.data.begin(), f.target.data.end()) == 0;
  }
  const NetSample m = make_net_sample(Module::mounter, &source, layout, 3);
  EXPECT_EQ(m.input.channels, 3 * layout.num_branches());
  EXPECT_EQ(count_peaks(m.target), 1);
  EXPECT_THROW(parse_module("dragon"), InvalidArgument);
}

TEST(TrainingSample, JointsTargetsHoldOneJointPerGroupInLayoutOrder) {
  const ShapeSource source(Category::body, kMakeHuman);
  const CategoryLayout layout = category_layout(Category::body);
  const NetSample s = make_net_sample(Module::joints, &source, layout, 5);
  EXPECT_EQ(s.input.channels, 3);
  ASSERT_EQ(s.target.channels, 3 * layout.num_joints());
  ASSERT_EQ(int(s.joints.size()), layout.num_joints());
  for (int j = 0; j < layout.num_joints(); ++j) {
    const ImageStack g = group(s.target, j);
    EXPECT_EQ(count_peaks(g), 1) << layout.joint_names[j];
    const Vec3 p = to_cartesian(parse_joint(g).position), want = to_cartesian(s.joints[j]);
    EXPECT_LT((p - want).norm(), 1.0 / 128) << layout.joint_names[j];
  }
}

/// What every zoom sample holds: a 64 x 64 view that saw surface, the maps of two joints, the
/// group's joint within 5 normal offsets (zoom_jitter per axis) of the view's centre, its child
/// over `min_bone` canonical units away and drawn within kZoomChildReach of the centre.
void expect_zoom_sample(const NetSample& s, const SampleOptions& o, double min_bone, std::uint64_t seed) {
  ASSERT_EQ(s.input.channels, 3) << seed;
  ASSERT_EQ(s.input.rows, 64) << seed;
  ASSERT_EQ(s.target.channels, 6) << seed;
  ASSERT_EQ(s.joints.size(), 2u) << seed;
  EXPECT_LT(s.joints[0].rho * o.zoom_radius, 5 * std::sqrt(3.0) * o.zoom_jitter) << seed;
  const double bone = (to_cartesian(s.joints[1]) - to_cartesian(s.joints[0])).norm() * o.zoom_radius;
  EXPECT_GT(bone, min_bone) << seed;
  EXPECT_LE(s.joints[1].rho, kZoomChildReach) << seed;
  EXPECT_GT(*std::max_element(s.input.data.begin(), s.input.data.end()), 0.f) << seed;  // the view saw surface
}

TEST(TrainingSample, ZoomTargetsHoldTheGroupsJointNearTheViewsCentreAndItsChild) {
  const ShapeSource source(Category::body, kMakeHuman);
  const CategoryLayout layout = category_layout(Category::body);
  SampleOptions o;
  o.profile_size = 128;
  o.heatmap_size = 64;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const NetSample s = make_net_sample(Module::zoom, &source, layout, seed, o);
    expect_zoom_sample(s, o, 0.05, seed);  // a wrist's hand or an ankle's foot
    if (s.joints.size() != 2u) continue;
    for (int g = 0; g < 2; ++g) {
      const Vec3 p = to_cartesian(parse_joint(group(s.target, g)).position), want = to_cartesian(s.joints[std::size_t(g)]);
      EXPECT_LT((p - want).norm(), 1.0 / 64) << seed << " " << g;
    }
  }
  EXPECT_EQ(make_net_sample(Module::zoom, &source, layout, 3, o).input.data,
            make_net_sample(Module::zoom, &source, layout, 3, o).input.data);  // deterministic
  EXPECT_THROW(make_net_sample(Module::zoom, &source, category_layout(Category::quadruped), 3, o), InvalidArgument);
}

// A hand's views: about one of a finger's last joints, its next joint (the tip or the third)
// a finger bone away.
TEST(TrainingSample, AHandsZoomViewsHoldAFingerJointAndTheNextOne) {
  const ShapeSource source(Category::hand, kMakeHuman);
  const CategoryLayout layout = category_layout(Category::hand);
  SampleOptions o;
  o.profile_size = 128;
  o.heatmap_size = 64;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    expect_zoom_sample(make_net_sample(Module::zoom, &source, layout, seed, o), o, 0.02, seed);
  }
}

// The ablation variants change one input channel each and nothing else of a sample.
TEST(TrainingSample, ProfileVariantsChangeTheirOwnChannelOnly) {
  const ShapeSource source(Category::body, kMakeHuman);
  const CategoryLayout layout = category_layout(Category::body);
  const NetSample standard = make_net_sample(Module::joints, &source, layout, 5);
  const std::pair<ProfileVariant, int> variants[] = {
      {ProfileVariant::innermost_ray, 0}, {ProfileVariant::mean_longitude, 1}, {ProfileVariant::mean_latitude, 2}};
  for (const auto& [variant, changed] : variants) {
    SampleOptions o;
    o.profile = variant;
    const NetSample s = make_net_sample(Module::joints, &source, layout, 5, o);
    EXPECT_EQ(s.target.data, standard.target.data);
    for (int c = 0; c < 3; ++c) {
      double diff = 0;
      for (int i = 0; i < s.input.rows * s.input.cols; ++i) diff += std::abs(s.input.channel(c)[i] - standard.input.channel(c)[i]);
      if (c == changed) EXPECT_GT(diff, 1.0) << profile_variant_name(variant);
      else EXPECT_EQ(diff, 0.0) << profile_variant_name(variant) << ", channel " << c;
    }
  }
}

// The Cartesian baseline: the same joints, P_xyz depth images in, heatmaps in the images' frame.
TEST(TrainingSample, CartesianSamplesPairDepthImagesWithCartesianMaps) {
  const ShapeSource source(Category::body, kMakeHuman);
  const CategoryLayout layout = category_layout(Category::body);
  const NetSample standard = make_net_sample(Module::joints, &source, layout, 5);
  SampleOptions o;
  o.profile = ProfileVariant::cartesian;  // the maps follow the images' frame
  const NetSample s = make_net_sample(Module::joints, &source, layout, 5, o);
  ASSERT_EQ(s.joints.size(), standard.joints.size());
  for (int j = 0; j < layout.num_joints(); ++j) {
    EXPECT_LT((to_cartesian(s.joints[j]) - to_cartesian(standard.joints[j])).norm(), 1e-12);
    const Vec3 p = to_cartesian(parse_joint(group(s.target, j), HeatmapFrame::cartesian).position);
    EXPECT_LT((p - to_cartesian(s.joints[j])).norm(), 2.0 / 128) << layout.joint_names[j];
  }
  EXPECT_NE(s.target.data, standard.target.data);
  for (int c = 0; c < 3; ++c) {
    double diff = 0;
    for (int i = 0; i < s.input.rows * s.input.cols; ++i) diff += std::abs(s.input.channel(c)[i] - standard.input.channel(c)[i]);
    EXPECT_GT(diff, 1.0) << "channel " << c;
  }
}

/// A few-step eraser run into a fresh temporary directory `name` (no shapes needed).
TrainOptions tiny_eraser_run(const std::string& name) {
  TrainOptions o;
  o.module = "eraser";
  o.batch = 2;
  o.validation_shapes = 2;
  o.progress = false;
  o.output = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(o.output);
  return o;
}

/// 40 steps of batch 4 at 1e-3 on generated shapes, validated once at the end on 4 shapes, into
/// a fresh temporary directory of that name.
TrainOptions short_shape_run(Category category, const std::string& module, const std::string& name) {
  TrainOptions o;
  o.category = category;
  o.module = module;
  o.steps = 40;
  o.batch = 4;
  o.learning_rate = 1e-3;
  o.validation_shapes = 4;
  o.validate_every = 40;
  o.progress = false;
  o.makehuman = kMakeHuman;
  o.output = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(o.output);
  return o;
}

/// Sum of |a - b| over every value of two weight files' tensors (same layout).
double summed_difference(const std::vector<NamedArray>& a, const std::vector<NamedArray>& b) {
  double diff = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    for (std::size_t i = 0; i < a[k].values.size(); ++i) diff += std::abs(a[k].values[i] - b[k].values[i]);
  return diff;
}

TEST(Trainer, ShortRunLowersTheLossAndResumes) {
  if (!std::filesystem::exists(kMakeHuman / "base.obj")) GTEST_SKIP() << "MakeHuman data not present";
  TrainOptions o = short_shape_run(Category::hand, "locnet", "supple_trainer_test");
  o.checkpoint_every = 20;
  const TrainSummary s = train(o);
  EXPECT_EQ(s.steps, 40);
  EXPECT_LT(s.last_loss, 0.7 * s.first_loss);
  EXPECT_TRUE(std::filesystem::exists(o.output / "locnet.safetensors"));
  o.steps = 45;
  o.resume = true;
  EXPECT_EQ(train(o).steps, 45);
  std::filesystem::remove(o.output / "locnet.opt.pt");  // as shipped: weights without Adam state
  o.steps = 48;
  EXPECT_EQ(train(o).steps, 48);
  // a resume with other targets or other inputs than the checkpoint's is refused
  TrainOptions other = o;
  other.steps = 50;
  other.sigma = 3;
  EXPECT_THROW(train(other), InputError);
  other.sigma = o.sigma;
  other.profile = ProfileVariant::mean_latitude;
  EXPECT_THROW(train(other), InputError);
  // a joints module warm-started from that LocNet: the backbone's layers are copied
  TrainOptions j = o;
  j.module = "joints";
  j.steps = 4;
  j.resume = false;
  j.validate_every = 4;
  j.init = o.output / "locnet.safetensors";
  EXPECT_EQ(train(j).steps, 4);
  std::ifstream state(o.output / "joints.json");
  const std::string text((std::istreambuf_iterator<char>(state)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"init\""), std::string::npos);
  EXPECT_EQ(read_model_description(o.output / "joints.json").outputs, category_layout(Category::hand).joint_names);
  EXPECT_EQ(read_model_description(o.output / "locnet.json").outputs.size(), 5u);  // the finger branches
  j.init = o.output / "missing.safetensors";
  std::filesystem::remove(o.output / "joints.safetensors");
  EXPECT_THROW(train(j), InputError);
  std::filesystem::remove_all(o.output);
  o.module = "dragonnet";
  EXPECT_THROW(train(o), InvalidArgument);
}

// A short zoom run lowers its loss and leaves a record the zoom network loads with its views.
TEST(Trainer, ShortZoomRunLowersTheLossAndLoadsAsAZoomNetwork) {
  if (!std::filesystem::exists(kMakeHuman / "base.obj")) GTEST_SKIP() << "MakeHuman data not present";
  TrainOptions o = short_shape_run(Category::body, "zoom", "supple_trainer_zoom_test");
  const TrainSummary s = train(o);
  EXPECT_LT(s.last_loss, 0.7 * s.first_loss);
  const ModelDescription d = read_model_description(o.output / "zoom.json");
  EXPECT_EQ(d.out_channels, 6);
  EXPECT_EQ(d.heatmap_size, ZoomOptions{}.heatmap_size);
  EXPECT_EQ(d.profile_size, ZoomOptions{}.profile_size);
  EXPECT_DOUBLE_EQ(d.zoom_radius, ZoomOptions{}.radius);
  nn::TorchZoomNetwork net(o.output);
  EXPECT_DOUBLE_EQ(net.view().radius, d.zoom_radius);
  const std::vector<ImageStack> maps = net.maps({ImageStack(3, 64, 64), ImageStack(3, 64, 64)});
  ASSERT_EQ(maps.size(), 2u);
  EXPECT_EQ(maps[0].channels, 6);
  EXPECT_EQ(maps[0].rows, 64);
  // a record without the views' radius is refused by name
  std::ofstream(o.output / "zoom.json") << R"({"module":"zoom","in_channels":3,"out_channels":6,"widths":[16,24,32,48,64,96]})";
  EXPECT_THROW(nn::TorchZoomNetwork{o.output}, InputError);
  o.category = Category::quadruped;  // no zoom groups: refused before anything is written
  std::filesystem::remove_all(o.output);
  EXPECT_THROW(train(o), InvalidArgument);
  EXPECT_FALSE(std::filesystem::exists(o.output / "zoom.safetensors"));
  std::filesystem::remove_all(o.output);
}

// With a weight average the model file holds the average, the raw file the optimised weights,
// and a resume continues both; without it there is no raw file.
TEST(Trainer, WeightAverageIsSavedBesideTheRawWeights) {
  TrainOptions o = tiny_eraser_run("supple_trainer_ema_test");
  o.steps = 4;
  o.validate_every = 4;
  o.checkpoint_every = 2;
  o.ema = 0.5;
  train(o);
  const auto average = read_weight_file(o.output / "eraser.safetensors");
  const auto raw = read_weight_file(o.output / "eraser.raw.safetensors");
  ASSERT_EQ(average.size(), raw.size());
  EXPECT_GT(summed_difference(raw, average), 0.0);
  o.steps = 6;
  o.resume = true;
  EXPECT_EQ(train(o).steps, 6);
  // resumed without the average: the optimised weights go on, and no stale raw file is left
  o.ema = 0;
  o.steps = 7;
  EXPECT_EQ(train(o).steps, 7);
  EXPECT_FALSE(std::filesystem::exists(o.output / "eraser.raw.safetensors"));
  std::filesystem::remove_all(o.output);  // a fresh run without the average writes none
  o.resume = false;
  o.steps = 2;
  train(o);
  EXPECT_FALSE(std::filesystem::exists(o.output / "eraser.raw.safetensors"));
  std::filesystem::remove_all(o.output);
}

// The learning-rate schedule drives Adam: a decay that reaches a final rate of 0 at the last
// step leaves that step's weights exactly as they were, where a constant rate moves them.
TEST(Trainer, DecayedRateReachesItsFinalValue) {
  TrainOptions o = tiny_eraser_run("supple_trainer_schedule_test");
  o.steps = 2;
  o.learning_rate = 1e-3;
  o.validate_every = 100;
  o.checkpoint_every = 1;
  train(o);
  const auto sum_of_changes = [&](const std::vector<NamedArray>& before) {
    return summed_difference(read_weight_file(o.output / "eraser.safetensors"), before);
  };
  const std::filesystem::path saved = o.output.string() + "_step2";
  std::filesystem::remove_all(saved);
  std::filesystem::copy(o.output, saved);
  const auto w2 = read_weight_file(o.output / "eraser.safetensors");
  o.resume = true;
  o.steps = 3;
  o.lr_final = 0;
  o.lr_decay_start = 2;
  train(o);
  EXPECT_EQ(sum_of_changes(w2), 0.0);
  EXPECT_EQ(read_model_description(o.output / "eraser.json").step, 3);
  std::filesystem::remove_all(o.output);
  std::filesystem::copy(saved, o.output);
  o.lr_final = -1;  // constant rate: step 3 moves the weights
  train(o);
  EXPECT_GT(sum_of_changes(w2), 0.0);
  o.lr_final = 2e-3;  // above the initial rate
  EXPECT_THROW(train(o), InvalidArgument);
  std::filesystem::remove_all(o.output);
  std::filesystem::remove_all(saved);
}

// A warm start matches the maps by name: a joint the new layout dropped gives nothing, one it
// gained starts fresh, the others come from wherever the saved model had them.
TEST(Trainer, WarmStartRowsFollowTheMapNames) {
  ModelDescription saved;
  saved.out_channels = 9;
  saved.outputs = {"head", "jaw", "ear"};
  EXPECT_EQ(warm_start_rows(saved, {"ear", "head"}, 6), (std::vector<int>{6, 7, 8, 0, 1, 2}));
  EXPECT_EQ(warm_start_rows(saved, {"head", "tail"}, 6), (std::vector<int>{0, 1, 2, -1, -1, -1}));
  // a record without names: an earlier layout that gained maps at its end
  saved.outputs.clear();
  saved.out_channels = 3;
  EXPECT_EQ(warm_start_rows(saved, {"head", "tail"}, 6), (std::vector<int>{0, 1, 2, -1, -1, -1}));
  saved.out_channels = 9;  // more maps than the new model: which ones is unknown
  EXPECT_EQ(warm_start_rows(saved, {"head", "tail"}, 6), (std::vector<int>(6, -1)));
}

}  // namespace
}  // namespace supple
