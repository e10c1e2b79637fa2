#include "skeleton/joint_map_skeleton.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/random.h"
#include "heatmap/joint_heatmap.h"

namespace supple {
namespace {

TEST(JointMapSkeleton, ExactMapsGiveTheJointsWithLayoutNamesAndParents) {
  for (Category c : {Category::body, Category::hand, Category::quadruped}) {
    const CategoryLayout layout = category_layout(c);
    Random rng(3);
    std::vector<Spherical> joints;
    ImageStack maps(3 * layout.num_joints(), 128, 128);
    for (int j = 0; j < layout.num_joints(); ++j) {
      joints.push_back({rng.uniform(0.1, 0.9), rng.uniform(0.2, M_PI - 0.2), rng.uniform(0, 2 * M_PI)});
      const ImageStack h = joint_heatmap({joints.back()});
      std::copy(h.data.begin(), h.data.end(), maps.data.begin() + std::size_t(j) * h.data.size());
    }
    AssemblyTrace trace;
    const Skeleton s = skeleton_from_joint_maps(maps, layout, &trace);
    ASSERT_EQ(int(s.joints.size()), layout.num_joints());
    for (int j = 0; j < layout.num_joints(); ++j) {
      EXPECT_EQ(s.joints[j].name, layout.joint_names[j]);
      EXPECT_EQ(s.joints[j].parent, layout.parents[j]);
      EXPECT_LT((s.joints[j].pos - to_cartesian(joints[j])).norm(), 0.5 / 128) << layout.joint_names[j];
      EXPECT_GT(s.joints[j].confidence, 0.8);
    }
    EXPECT_EQ(trace.branch_maps.channels, 3 * layout.num_branches());
    EXPECT_EQ(trace.branch_of_joint[layout.root], -1);
    // each branch map holds the root's peak and its own joints' peaks
    const ImageStack b0 = channel_group(trace.branch_maps, 0);
    EXPECT_EQ(count_peaks(b0), 1 + int(layout.branches[0].joints.size()));
  }
}

TEST(JointMapSkeleton, RejectsMapsOfTheWrongSize) {
  EXPECT_THROW(skeleton_from_joint_maps(ImageStack(9, 8, 8), category_layout(Category::hand)), InvalidArgument);
}

}  // namespace
}  // namespace supple
