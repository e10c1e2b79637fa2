#include "io/skeleton_json.h"

#include <gtest/gtest.h>

#include "../test_files.h"
#include "core/errors.h"

namespace supple {
namespace {

TEST(SkeletonJson, RoundTrip) {
  Skeleton s;
  s.category = "hand";
  s.joints = {{"wrist", -1, Vec3(0.1, 0.2, 0.3), true, 1}, {"thumb1", 0, Vec3(1, 2, 3), false, 1}};
  const Skeleton t = parse_skeleton_json(encode_skeleton_json(s), "s.json");
  EXPECT_EQ(t.category, "hand");
  ASSERT_EQ(t.joints.size(), 2u);
  EXPECT_EQ(t.joints[1].name, "thumb1");
  EXPECT_EQ(t.joints[1].parent, 0);
  EXPECT_FALSE(t.joints[1].weighted);
  EXPECT_EQ(t.joints[0].pos, s.joints[0].pos);
}

TEST(SkeletonJson, ReadsTheSharedRealDataSchema) {
  const auto p = std::filesystem::path(SUPPLE_SOURCE_DIR) / ".." / "shared" / "realdata" / "hand_webxr_left" / "skeleton.json";
  if (!std::filesystem::exists(p)) GTEST_SKIP() << "shared real data not present";
  const Skeleton s = read_skeleton_json(p);
  EXPECT_EQ(s.joints.size(), 25u);
  EXPECT_EQ(s.joints[0].name, "pinky-finger-tip");
  int roots = 0;
  for (const Joint& j : s.joints) roots += j.parent == -1;
  EXPECT_GE(roots, 1);
}

TEST(SkeletonJson, BrokenFilesAreRejected) {
  const std::vector<std::string> bad = {
      "", "{", "[]", R"({"joints": 3})", R"({"joints": [{"name": "a"}]})",
      R"({"joints": [{"pos": [0, 0]}]})", R"({"joints": [{"pos": [0, "x", 0]}]})",
      R"({"joints": [{"pos": [0, 0, 0], "parent": 5}]})",
      R"({"joints": [{"pos": [0, 0, 0], "parent": 1}, {"pos": [0, 0, 0], "parent": 0}]})",
      R"({"joints": [{"pos": [0, 0, 0], "parent": 0}]})", R"({"joints": [{"pos": [1e999, 0, 0]}]})"};
  for (const std::string& text : bad) EXPECT_THROW(parse_skeleton_json(text, "bad.json"), InputError) << text;
  EXPECT_THROW(read_skeleton_json("/nonexistent/skeleton.json"), InputError);
}

}  // namespace
}  // namespace supple
