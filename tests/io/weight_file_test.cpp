#include "io/weight_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "core/errors.h"
#include "../test_files.h"

namespace supple {
namespace {

std::vector<NamedArray> sample_arrays() {
  NamedArray conv{"stem.weight", {2, 3, 1, 2}, {}}, bias{"stem.bias", {2}, {0.5f, -1.25f}}, empty{"unused", {0}, {}};
  for (int i = 0; i < 12; ++i) conv.values.push_back(0.1f * float(i) - 0.3f);
  return {conv, bias, empty};
}

/// Bytes of a file whose header is `json` (padding none) followed by `data`.
std::string with_header(const std::string& json, const std::string& data) {
  std::string out;
  for (int i = 0; i < 8; ++i) out.push_back(char((json.size() >> (8 * i)) & 0xff));
  return out + json + data;
}

std::string floats(std::initializer_list<float> v) {
  std::string s(v.size() * 4, '\0');
  std::memcpy(s.data(), std::data(v), s.size());
  return s;
}

TEST(WeightFile, RoundTripKeepsNamesShapesAndValuesSortedByName) {
  const std::vector<NamedArray> back = decode_weight_file(encode_weight_file(sample_arrays()), "w");
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[0].name, "stem.bias");
  EXPECT_EQ(back[1].name, "stem.weight");
  EXPECT_EQ(back[2].name, "unused");
  EXPECT_EQ(back[0].values, (std::vector<float>{0.5f, -1.25f}));
  EXPECT_EQ(back[1].shape, (std::vector<std::int64_t>{2, 3, 1, 2}));
  EXPECT_EQ(back[1].values, sample_arrays()[0].values);
  EXPECT_TRUE(back[2].values.empty());
}

// The layout the safetensors format documents: header length, JSON, data 8-byte aligned.
TEST(WeightFile, BytesFollowTheSafetensorsLayout) {
  const std::string b = encode_weight_file({{"a", {2}, {1.0f, 2.0f}}});
  std::uint64_t n = 0;
  for (int i = 7; i >= 0; --i) n = (n << 8) | std::uint8_t(b[std::size_t(i)]);
  EXPECT_EQ((8 + n) % 8, 0u);
  EXPECT_EQ(b.size(), 8 + n + 8);
  EXPECT_NE(b.find(R"("a":{"data_offsets":[0,8],"dtype":"F32","shape":[2]})"), std::string::npos) << b.substr(8, n);
  EXPECT_EQ(b.substr(8 + n), floats({1.0f, 2.0f}));
}

TEST(WeightFile, ReadsWhatItWritesAndSkipsMetadata) {
  test::TempDir dir;
  const auto path = dir.path() / "m.safetensors";
  write_weight_file(path, sample_arrays());
  EXPECT_EQ(read_weight_file(path).size(), 3u);
  const auto meta = with_header(R"({"__metadata__":{"format":"pt"},"x":{"dtype":"F32","shape":[1],"data_offsets":[0,4]}})", floats({3}));
  EXPECT_EQ(decode_weight_file(meta, "m").at(0).values.at(0), 3.0f);
}

TEST(WeightFile, RejectsBrokenFilesNamingThem) {
  test::TempDir dir;
  const std::string good = encode_weight_file(sample_arrays());
  const std::string one = floats({1});
  const auto entry = [](const std::string& body) { return "{\"x\":" + body + "}"; };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "shorter than"},
      {good.substr(0, 5), "shorter than"},
      {good.substr(0, good.size() - 4), "outside the data"},
      {std::string(8, '\xff') + "{}", "header length"},
      {with_header("{\"x\":", one), "not a JSON object"},
      {with_header("[1,2]", one), "not a JSON object"},
      {with_header(entry(R"({"dtype":"F32","shape":[1]})"), one), "needs dtype"},
      {with_header(entry(R"({"dtype":"F16","shape":[2],"data_offsets":[0,4]})"), one), "dtype"},
      {with_header(entry(R"({"dtype":"F32","shape":[-1],"data_offsets":[0,4]})"), one), "non-negative"},
      {with_header(entry(R"({"dtype":"F32","shape":[1,1,1,1,1,1,1,1,1],"data_offsets":[0,4]})"), one), "at most 8"},
      {with_header(entry(R"({"dtype":"F32","shape":[2],"data_offsets":[0,4]})"), one), "do not match its shape"},
      {with_header(entry(R"({"dtype":"F32","shape":[4294967296,4294967296],"data_offsets":[0,4]})"), one), "do not match"},
      {with_header(entry(R"({"dtype":"F32","shape":[1],"data_offsets":[4,0]})"), one), "outside the data"},
      {with_header(entry(R"({"dtype":"F32","shape":[1],"data_offsets":[0,4]})"), one + one), "no tensor covers"},
      {with_header(R"({"x":{"dtype":"F32","shape":[1],"data_offsets":[0,4]},"y":{"dtype":"F32","shape":[1],"data_offsets":[0,4]}})", one),
       "overlap"},
      {with_header(entry(R"({"dtype":"F32","shape":[1],"data_offsets":[0,4]})"), floats({std::nanf("")})), "not finite"},
      {with_header(entry(R"({"dtype":"F32","shape":[1],"data_offsets":[0,4]})"),
                   floats({std::numeric_limits<float>::infinity()})), "not finite"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto path = dir.write("bad" + std::to_string(i) + ".safetensors", cases[i].first);
    test::expect_input_error([&] { read_weight_file(path); }, path.string(), cases[i].second);
  }
  test::expect_input_error([&] { read_weight_file(dir.path() / "missing.safetensors"); }, "missing.safetensors", "not found");
}

TEST(WeightFile, RefusesToWriteInconsistentArrays) {
  EXPECT_THROW(encode_weight_file({{"a", {3}, {1.0f}}}), InvalidArgument);
  EXPECT_THROW(encode_weight_file({{"a", {1}, {1.0f}}, {"a", {1}, {2.0f}}}), InvalidArgument);
  EXPECT_THROW(encode_weight_file({{"", {1}, {1.0f}}}), InvalidArgument);
}

}  // namespace
}  // namespace supple
