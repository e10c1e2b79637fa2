#include "train/trainer.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "train/training_sample.h"

namespace supple {
namespace {

const std::filesystem::path kMakeHuman = std::filesystem::path(SUPPLE_SOURCE_DIR) / ".." / "shared" / "makehuman";

TEST(TrainingSample, TargetsHoldRootAndBranchJoints) {
  const ShapeSource source(Category::quadruped, kMakeHuman, 1.0);
  const CategoryLayout layout = category_layout(Category::quadruped);
  const TrainingSample s = make_training_sample(source, layout, 5);
  EXPECT_EQ(s.profile.channels, 3);
  EXPECT_EQ(s.profile.rows, 256);
  EXPECT_EQ(s.branch_heatmaps.channels, 3 * layout.num_branches());
  EXPECT_EQ(s.joints.size(), 33u);
  for (const Spherical& j : s.joints) EXPECT_LT(j.rho, 1.0 / 1.1 + 1e-9);
  // branch b's map counts its joints plus the root
  for (int b = 0; b < layout.num_branches(); ++b) {
    ImageStack one(3, 128, 128);
    std::copy_n(s.branch_heatmaps.data.begin() + std::size_t(3 * b) * 128 * 128, one.data.size(), one.data.begin());
    const int peaks = count_peaks(one);
    EXPECT_GE(peaks, 2) << layout.branches[b].name;
    EXPECT_LE(peaks, int(layout.branches[b].joints.size()) + 1) << layout.branches[b].name;
  }
  // deterministic by seed
  EXPECT_EQ(make_training_sample(source, layout, 5).profile.data, s.profile.data);
}

TEST(Trainer, ShortRunLowersTheLossAndResumes) {
  if (!std::filesystem::exists(kMakeHuman / "base.obj")) GTEST_SKIP() << "MakeHuman data not present";
  TrainOptions o;
  o.category = Category::hand;
  o.steps = 40;
  o.batch = 4;
  o.learning_rate = 1e-3;
  o.validation_shapes = 4;
  o.validate_every = 40;
  o.checkpoint_every = 20;
  o.progress = false;
  o.makehuman = kMakeHuman;
  o.output = std::filesystem::temp_directory_path() / "supple_trainer_test";
  std::filesystem::remove_all(o.output);
  const TrainSummary s = train(o);
  EXPECT_EQ(s.steps, 40);
  EXPECT_LT(s.last_loss, 0.7 * s.first_loss);
  EXPECT_TRUE(std::filesystem::exists(o.output / "locnet.pt"));
  o.steps = 45;
  o.resume = true;
  EXPECT_EQ(train(o).steps, 45);
  std::filesystem::remove_all(o.output);
  o.module = "dragonnet";
  EXPECT_THROW(train(o), InvalidArgument);
}

}  // namespace
}  // namespace supple
