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
      "out_channels":72,"widths":[16,24,32,48,64,96],"wall_seconds":4507.4})");
  const ModelDescription d = read_model_description(p);
  EXPECT_EQ(d.in_channels, 3);
  EXPECT_EQ(d.out_channels, 72);
  EXPECT_EQ(d.widths, (std::vector<int>{16, 24, 32, 48, 64, 96}));
  EXPECT_EQ(d.step, 2200);
  EXPECT_EQ(d.category, "body");
  EXPECT_EQ(d.module, "joints");
}

TEST(ModelDescription, DefaultsForOptionalFields) {
  const ModelDescription d = parse_model_description(R"({"widths":[1,2,3,4,5,6]})", "m.json");
  EXPECT_EQ(d.in_channels, 3);
  EXPECT_EQ(d.out_channels, 3);
  EXPECT_EQ(d.step, 0);
  EXPECT_EQ(d.profile, "standard");
  EXPECT_EQ(d.category, "");
  EXPECT_EQ(d.module, "");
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
