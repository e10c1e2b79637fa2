#include "skeleton/zoom_refinement.h"

#include <map>

#include <gtest/gtest.h>

#include "geometry/primitive_shapes.h"
#include "heatmap/joint_heatmap.h"
#include "profile/profile_grid.h"

namespace supple {
namespace {

/// A body's left arm end: elbow, wrist, hand (canonical).
Skeleton arm(const std::string& category = "body") {
  Skeleton s;
  s.category = category;
  s.joints.push_back({"left_elbow", -1, Vec3(0.3, 0, 0), true, 1});
  s.joints.push_back({"left_wrist", 0, Vec3(0.5, 0, 0), true, 1});
  s.joints.push_back({"left_hand", 1, Vec3(0.6, 0, 0), true, 1});
  return s;
}

/// A model that maps every view's joint to `joint` and its child to `child` (view frame), and
/// counts its calls and the views it saw.
struct FixedModel {
  Vec3 joint, child;
  int calls = 0, views = 0;
  ZoomModel model() {
    ZoomModel m;
    m.maps = [this](const std::vector<ImageStack>& images) {
      ++calls;
      std::vector<ImageStack> out;
      for (const ImageStack& i : images) {
        EXPECT_EQ(i.channels, 3);
        EXPECT_EQ(i.rows, ZoomOptions{}.heatmap_size);
        ++views;
        HeatmapOptions h;
        h.rows = h.cols = i.rows;
        ImageStack maps(6, i.rows, i.cols);
        const ImageStack a = joint_heatmap({to_spherical(joint)}, h), b = joint_heatmap({to_spherical(child)}, h);
        std::copy(a.data.begin(), a.data.end(), maps.data.begin());
        std::copy(b.data.begin(), b.data.end(), maps.data.begin() + long(a.data.size()));
        out.push_back(maps);
      }
      return out;
    };
    return m;
  }
};

const Mesh kSurface = make_icosphere(3, Vec3(0.5, 0, 0), 0.05);

TEST(ZoomRefinement, TheJointAndItsChildGoWhereTheViewsMapsPutThem) {
  Skeleton s = arm();
  FixedModel f{Vec3(0.1, -0.1, 0.05), Vec3(0.4, 0.1, 0)};
  EXPECT_EQ(refine_in_zoom_views(s, kSurface, f.model()), 2);
  EXPECT_EQ(f.calls, 1);
  EXPECT_EQ(f.views, 1);  // the one group the skeleton holds
  const double r = ZoomOptions{}.radius;
  // to the maps' parse: a small part of a pixel in the view
  EXPECT_LT((s.joints[1].pos - (Vec3(0.5, 0, 0) + r * f.joint)).norm(), 0.05 * r);
  EXPECT_LT((s.joints[2].pos - (Vec3(0.5, 0, 0) + r * f.child)).norm(), 0.05 * r);
  EXPECT_EQ(s.joints[0].pos, Vec3(0.3, 0, 0));  // the elbow is not among the joints placed
}

TEST(ZoomRefinement, AJointIsPlacedByTheViewCentredOnItNotOneThatSeesItAsAChild) {
  Skeleton s;  // a hand's index finger end: index2 -> index3 -> index4 (the tip)
  s.category = "hand";
  s.joints.push_back({"index2", -1, Vec3(0.3, 0, 0), true, 1});
  s.joints.push_back({"index3", 0, Vec3(0.5, 0, 0), true, 1});
  s.joints.push_back({"index4", 1, Vec3(0.6, 0, 0), true, 1});
  FixedModel f{Vec3(0.1, 0.05, 0), Vec3(0.4, 0, 0)};
  ZoomRefineOptions o;
  o.joints = {"index2", "index3"};
  EXPECT_EQ(refine_in_zoom_views(s, kSurface, f.model(), o), 2);
  EXPECT_EQ(f.views, 2);  // about index2 and about index3
  const double r = ZoomOptions{}.radius;
  EXPECT_LT((s.joints[0].pos - (Vec3(0.3, 0, 0) + r * f.joint)).norm(), 0.05 * r);
  // index3 from its own view, not as the index2 view's child (0.3 + 0.4 r)
  EXPECT_LT((s.joints[1].pos - (Vec3(0.5, 0, 0) + r * f.joint)).norm(), 0.05 * r);
  EXPECT_EQ(s.joints[2].pos, Vec3(0.6, 0, 0));  // the tip is not listed
}

TEST(ZoomRefinement, EachRoundCentresItsViewOnTheLastOnesPlace) {
  Skeleton s = arm();
  FixedModel f{Vec3(0.08, 0, 0), Vec3(0.3, 0, 0)};
  ZoomRefineOptions o;
  o.rounds = 2;
  refine_in_zoom_views(s, kSurface, f.model(), o);
  EXPECT_EQ(f.calls, 2);
  const double r = ZoomOptions{}.radius;
  EXPECT_NEAR(s.joints[1].pos.x(), 0.5 + 2 * 0.08 * r, 0.05 * r);  // the wrist's view moved with it
  EXPECT_NEAR(s.joints[2].pos.x(), 0.5 + 0.08 * r + 0.3 * r, 0.05 * r);
}

TEST(ZoomRefinement, AMoveOverTheBoundIsRefused) {
  Skeleton s = arm();
  FixedModel f{Vec3(0.05, 0, 0), Vec3(0.9, 0, 0)};  // the hand would go 0.125 from the wrist's view centre
  EXPECT_EQ(refine_in_zoom_views(s, kSurface, f.model()), 1);
  EXPECT_NEAR(s.joints[1].pos.x(), 0.5 + 0.05 * ZoomOptions{}.radius, 0.01);
  EXPECT_EQ(s.joints[2].pos, Vec3(0.6, 0, 0));
}

TEST(ZoomRefinement, OnlyTheJointsItPlacesMove) {
  Skeleton s = arm();
  FixedModel f{Vec3(0.1, 0, 0), Vec3(0.3, 0, 0)};
  ZoomRefineOptions o;
  o.joints = {"left_hand"};
  EXPECT_EQ(refine_in_zoom_views(s, kSurface, f.model(), o), 1);
  EXPECT_EQ(f.views, 1);  // looked about the wrist
  EXPECT_EQ(s.joints[1].pos, Vec3(0.5, 0, 0));
  EXPECT_NEAR(s.joints[2].pos.x(), 0.5 + 0.3 * ZoomOptions{}.radius, 0.01);
  // a leg's end is a zoom group too, but by default not placed: no view is made for it
  Skeleton leg;
  leg.category = "body";
  leg.joints.push_back({"left_ankle", -1, Vec3(0.5, 0, 0), true, 1});
  leg.joints.push_back({"left_foot", 0, Vec3(0.6, 0, 0), true, 1});
  EXPECT_EQ(refine_in_zoom_views(leg, kSurface, f.model()), 0);
  EXPECT_EQ(f.calls, 1);
}

// The views each category's default placing makes: a body's two wrist views place the wrist
// and its hand; a hand's nine place their centre joint, and only the views about the third
// joints place the tip (the third joint of a finger is placed by its own view, not as the second
// joint's child).
TEST(ZoomRefinement, TheDefaultViewsPlaceEachJointOnce) {
  const std::vector<ZoomLook> body = zoom_looks(Category::body, zoom_placed_joints(Category::body));
  ASSERT_EQ(body.size(), 2u);
  for (const ZoomLook& z : body) {
    EXPECT_NE(z.group.joint.find("wrist"), std::string::npos);
    EXPECT_TRUE(z.place_joint && z.place_child);
  }
  const std::vector<std::string> placed = zoom_placed_joints(Category::hand);
  const std::vector<ZoomLook> hand = zoom_looks(Category::hand, placed);
  ASSERT_EQ(hand.size(), 9u);
  std::map<std::string, int> times;
  for (const ZoomLook& z : hand) {
    EXPECT_TRUE(z.place_joint) << z.group.joint;
    if (z.place_joint) ++times[z.group.joint];
    if (z.place_child) ++times[z.group.child];
    EXPECT_EQ(z.place_child, z.group.child.back() == '4') << z.group.joint;
  }
  for (const std::string& j : placed) EXPECT_EQ(times[j], 1) << j;
  EXPECT_TRUE(zoom_looks(Category::body, {"left_elbow"}).empty());  // no view is centred on it, none sees it
  EXPECT_TRUE(zoom_looks(Category::quadruped, {"head"}).empty());
}

TEST(ZoomRefinement, OtherCategoriesAndAnEmptyModelAreLeftAlone) {
  FixedModel f{Vec3(0.1, 0, 0), Vec3(0.3, 0, 0)};
  Skeleton animal = arm("quadruped"), none = arm("");
  EXPECT_EQ(refine_in_zoom_views(animal, kSurface, f.model()), 0);
  EXPECT_EQ(refine_in_zoom_views(none, kSurface, f.model()), 0);
  EXPECT_EQ(f.calls, 0);
  Skeleton body = arm();
  EXPECT_EQ(refine_in_zoom_views(body, kSurface, ZoomModel{}), 0);
  EXPECT_EQ(body.joints[1].pos, Vec3(0.5, 0, 0));
}

}  // namespace
}  // namespace supple
