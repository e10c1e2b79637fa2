#include "io/model_description.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include "../test_files.h"
#include "core/errors.h"

namespace supple {
namespace {

TEST(ModelDescription, ReadsWhatTrainingWrites) {
  test::TempDir dir;
  const auto p = dir.write("joints.json", R"({"category":"body","module":"joints","step":2200,"in_channels":3,
      "out_channels":6,"widths":[16,24,32,48,64,96],"wall_seconds":4507.4,"sigma":2.0,
      "init":"body/joints.safetensors","outputs":["pelvis","spine1"],"heatmap_size":64,"profile_size":128,
      "zoom_radius":0.25})");
  const ModelDescription d = read_model_description(p);
  EXPECT_EQ(d.in_channels, 3);
  EXPECT_EQ(d.out_channels, 6);
  EXPECT_EQ(d.widths, (std::vector<int>{16, 24, 32, 48, 64, 96}));
  EXPECT_EQ(d.step, 2200);
  EXPECT_EQ(d.category, "body");
  EXPECT_EQ(d.module, "joints");
  EXPECT_EQ(d.outputs, (std::vector<std::string>{"pelvis", "spine1"}));
  EXPECT_DOUBLE_EQ(d.wall_seconds, 4507.4);
  EXPECT_DOUBLE_EQ(d.sigma, 2.0);
  EXPECT_EQ(d.init, "body/joints.safetensors");
  EXPECT_EQ(d.heatmap_size, 64);
  EXPECT_EQ(d.profile_size, 128);
  EXPECT_DOUBLE_EQ(d.zoom_radius, 0.25);
}

TEST(ModelDescription, DefaultsForOptionalFields) {
  const ModelDescription d = parse_model_description(R"({"widths":[1,2,3,4,5,6]})", "m.json");
  EXPECT_EQ(d.in_channels, 3);
  EXPECT_EQ(d.out_channels, 3);
  EXPECT_EQ(d.step, 0);
  EXPECT_EQ(d.profile, "standard");
  EXPECT_EQ(d.category, "");
  EXPECT_EQ(d.module, "");
  EXPECT_TRUE(d.outputs.empty());
  EXPECT_EQ(d.wall_seconds, 0);
  EXPECT_EQ(d.sigma, 0);
  EXPECT_EQ(d.init, "");
  EXPECT_EQ(d.heatmap_size, 0);
  EXPECT_EQ(d.profile_size, 0);
  EXPECT_EQ(d.zoom_radius, 0);
}

TEST(ModelDescription, BadRecordsNameTheFileAndTheField) {
  const std::pair<std::string, std::string> cases[] = {
      {"{", "invalid JSON"},
      {"[1,2]", "lacks \"widths\""},
      {R"({"step":3})", "lacks \"widths\""},
      {R"({"widths":"wide"})", "6 layer widths"},
      {R"({"widths":[1,2,3]})", "6 layer widths"},
      {R"({"widths":[16,24,32,48,64,-96]})", "\"widths\" entries"},
      {R"({"widths":[16,24,32,48,64,1000000000]})", "\"widths\" entries"},
      {R"({"widths":[16,24,32,48,64,9.5]})", "\"widths\" entries"},
      {R"({"widths":[16,24,32,48,64,96],"in_channels":0})", "\"in_channels\""},
      {R"({"widths":[16,24,32,48,64,96],"out_channels":"72"})", "\"out_channels\""},
      {R"({"widths":[16,24,32,48,64,96],"step":-1})", "\"step\""},
      {R"({"widths":[16,24,32,48,64,96],"profile":2})", "\"profile\""},
      {R"({"widths":[16,24,32,48,64,96],"category":["body"]})", "\"category\""},
      {R"({"widths":[16,24,32,48,64,96],"module":null})", "\"module\""},
      {R"({"widths":[16,24,32,48,64,96],"init":1})", "\"init\""},
      {R"({"widths":[16,24,32,48,64,96],"out_channels":6,"outputs":["a"]})", "one map per 3 output channels"},
      {R"({"widths":[16,24,32,48,64,96],"out_channels":6,"outputs":"ab"})", "one map per 3 output channels"},
      {R"({"widths":[16,24,32,48,64,96],"out_channels":6,"outputs":["a",2]})", "\"outputs\" entries"},
      {R"({"widths":[16,24,32,48,64,96],"wall_seconds":-1})", "\"wall_seconds\""},
      {R"({"widths":[16,24,32,48,64,96],"sigma":0})", "\"sigma\" must be a positive"},
      {R"({"widths":[16,24,32,48,64,96],"sigma":"2"})", "\"sigma\""},
      {R"({"widths":[16,24,32,48,64,96],"zoom_radius":-0.25})", "\"zoom_radius\" must be a positive"},
      {R"({"widths":[16,24,32,48,64,96],"heatmap_size":0})", "\"heatmap_size\""},
      {R"({"widths":[16,24,32,48,64,96],"profile_size":100000})", "\"profile_size\""},
      {R"({"widths":[16,24,32,48,64,96],"heatmap_size":64,"profile_size":100})", "a multiple of \"heatmap_size\""},
  };
  for (const auto& [text, why] : cases) {
    test::expect_input_error([&] { parse_model_description(text, "m.json"); }, "m.json", why);
  }
}

TEST(ModelDescription, MissingFile) {
  EXPECT_THROW(read_model_description("/nonexistent/joints.json"), InputError);
}

}  // namespace
}  // namespace supple
