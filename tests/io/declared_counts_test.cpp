#include "io/declared_counts.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>

#include "../test_files.h"
#include "core/errors.h"
#include "io/mesh_reader.h"
#include "io/point_cloud_reader.h"

namespace supple {
namespace {

using test::TempDir;

const std::string kPlyHead =
    "ply\nformat binary_little_endian 1.0\ncomment a comment\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";

std::string small_binary_ply() {
  std::string s = kPlyHead;
  for (int v = 0; v < 3; ++v) {
    const float xy[2] = {float(v == 1), float(v == 2)};
    const double z = 0;
    s.append(reinterpret_cast<const char*>(xy), sizeof xy);
    s.append(reinterpret_cast<const char*>(&z), sizeof z);
  }
  s += char(3);
  const int idx[3] = {0, 1, 2};
  s.append(reinterpret_cast<const char*>(idx), sizeof idx);
  return s;
}

/// Expects check_declared_counts to throw an InputError naming the file and containing `fragment`.
void expect_rejected(const std::filesystem::path& p, const std::string& fragment, const DeclaredLimits& limits = {}) {
  test::expect_input_error([&] { check_declared_counts(p, limits); }, p.string(), fragment);
}

TEST(PlyHeader, ParsesElementsAndRecordSizes) {
  TempDir dir;
  const PlyHeader h = read_ply_header(dir.write("a.ply", small_binary_ply()));
  EXPECT_EQ(h.format, PlyHeader::Format::binary_little_endian);
  ASSERT_EQ(h.elements.size(), 2u);
  EXPECT_EQ(h.count("vertex"), 3u);
  EXPECT_EQ(h.count("face"), 1u);
  EXPECT_EQ(h.count("edge"), 0u);
  EXPECT_EQ(h.elements[0].min_record_bytes, 16u);  // float, float, double
  EXPECT_EQ(h.elements[1].min_record_bytes, 1u);   // an empty list: its uchar count
  EXPECT_EQ(h.header_bytes, kPlyHead.size());
}

TEST(PlyHeader, AsciiRecordsNeedTwoBytesPerProperty) {
  TempDir dir;
  const PlyHeader h = read_ply_header(dir.write(
      "a.ply", "ply\r\nformat ascii 1.0\r\nelement vertex 2\r\nproperty float x\r\nproperty float y\r\nend_header\r\n0 0\n1 1\n"));
  EXPECT_EQ(h.format, PlyHeader::Format::ascii);
  EXPECT_EQ(h.elements[0].min_record_bytes, 4u);
}

TEST(PlyHeader, MalformedHeadersAreRejected) {
  TempDir dir;
  const std::pair<std::string, std::string> cases[] = {
      {"solid x\n", "no \"ply\" magic"},
      {"ply\nformat ascii 1.0\nelement vertex -3\nend_header\n", "malformed PLY element"},
      {"ply\nformat ascii 1.0\nelement vertex 99999999999999999999999\nend_header\n", "malformed PLY element"},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty quaternion x\nend_header\n", "unknown PLY property type"},
      {"ply\nformat ascii 1.0\nproperty float x\nend_header\n", "before any element"},
      {"ply\nformat ebcdic 1.0\nend_header\n", "unknown PLY format"},
      {"ply\nelement vertex 1\nend_header\n", "lacks a format"},
      {"ply\nformat ascii 1.0\nelement vertex 1\n", "no end_header"},
      // found by fuzz/ (fuzz_ply): assimp aborted on headers like these
      {"ply\nformat ascii 1.0\nelement vertex 1\npvofyoty float z\nend_header\n", "unknown PLY header line"},
      {"ply\nformat ascii 1.0\nelement face 1\nelement face 1\nend_header\n", "twice"},
  };
  for (const auto& [text, why] : cases) {
    const auto p = dir.write("bad.ply", text);
    test::expect_input_error([&] { read_ply_header(p); }, p.string(), why);
  }
}

TEST(DeclaredCounts, ValidFilesPass) {
  TempDir dir;
  EXPECT_NO_THROW(check_declared_counts(dir.write("a.ply", small_binary_ply()), {}));
  EXPECT_NO_THROW(check_declared_counts(dir.write("a.obj", "anything: OBJ declares no counts"), {}));
}

TEST(DeclaredCounts, PlyCountsMustFitTheFile) {
  TempDir dir;
  std::string huge = small_binary_ply();
  huge.replace(huge.find("vertex 3"), 8, "vertex 20000000");
  expect_rejected(dir.write("huge.ply", huge), "truncated");
  std::string cut = small_binary_ply();
  cut.resize(cut.size() - 20);  // the face and part of a vertex: under the 49 bytes declared
  expect_rejected(dir.write("cut.ply", cut), "truncated");
  DeclaredLimits few;
  few.max_vertices = 2;
  expect_rejected(dir.write("over.ply", small_binary_ply()), "more than the limit of 2", few);
}

TEST(DeclaredCounts, MeshReaderChecksBeforeParsing) {
  TempDir dir;
  std::string huge = small_binary_ply();
  huge.replace(huge.find("face 1"), 6, "face 40000000");
  const auto p = dir.write("huge.ply", huge);
  test::expect_input_error([&] { read_mesh(p); }, p.string(), "truncated");
  // OFF: counts beyond what the file can hold
  const auto off = dir.write("huge.off", "OFF\n3000000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_THROW(read_mesh(off), InputError);
  MeshReadLimits few;
  few.max_faces = 1;
  EXPECT_THROW(read_mesh(dir.write("two.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n"), few), InputError);
}

TEST(DeclaredCounts, BinaryStlFacetCount) {
  TempDir dir;
  auto stl = [](std::uint32_t declared, int stored) {
    std::string s(80, 'x');
    s.append(reinterpret_cast<const char*>(&declared), 4);
    s.append(std::size_t(stored) * 50, '\0');
    return s;
  };
  EXPECT_NO_THROW(check_declared_counts(dir.write("ok.stl", stl(2, 2)), {}));
  expect_rejected(dir.write("huge.stl", stl(100000000, 1)), "truncated");
  DeclaredLimits few;
  few.max_faces = 1;
  expect_rejected(dir.write("over.stl", stl(2, 2)), "more than the limit of 1", few);
  // an ASCII STL passes through to the parser
  EXPECT_NO_THROW(check_declared_counts(dir.write("a.stl", "solid t\n" + std::string(200, ' ') + "\nendsolid t\n"), {}));
}

/// A glTF with one buffer of `bytes` base64 bytes, one view over it, and one accessor.
std::string gltf(int buffer_bytes, int data_bytes, int count, const std::string& type = "VEC3") {
  const std::string data((data_bytes + 2) / 3 * 4, 'A');
  return R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":)" + std::to_string(buffer_bytes) +
         R"(,"uri":"data:application/octet-stream;base64,)" + data + R"("}],"bufferViews":[{"buffer":0,"byteLength":)" +
         std::to_string(buffer_bytes) + R"(}],"accessors":[{"bufferView":0,"componentType":5126,"count":)" +
         std::to_string(count) + R"(,"type":")" + type + R"("}]})";
}

TEST(DeclaredCounts, GltfAccessorsBuffersAndViews) {
  TempDir dir;
  EXPECT_NO_THROW(check_declared_counts(dir.write("ok.gltf", gltf(36, 36, 3)), {}));
  expect_rejected(dir.write("acc.gltf", gltf(36, 36, 4)), "more than its bufferView holds");
  expect_rejected(dir.write("buf.gltf", gltf(3600000, 36, 3)), "more than its data holds");
  expect_rejected(dir.write("type.gltf", gltf(36, 36, 3, "VEC7")), "unknown component type");
  expect_rejected(dir.write("json.gltf", "{not json"), "invalid glTF JSON");
  expect_rejected(dir.write("neg.gltf", R"({"accessors":[{"count":-1}]})"), "not a non-negative integer");
  expect_rejected(dir.write("zeros.gltf", R"({"accessors":[{"count":4000000000000,"componentType":5126,"type":"VEC3"}]})"),
                  "more than the limit");
}

std::string glb(const std::string& json, std::uint32_t bin_declared, std::uint32_t bin_stored) {
  std::string j = json;
  while (j.size() % 4) j += ' ';
  std::string s(12, '\0');
  const std::uint32_t head[2] = {std::uint32_t(j.size()), 0x4E4F534Au};
  s.append(reinterpret_cast<const char*>(head), 8);
  s += j;
  const std::uint32_t bin[2] = {bin_declared, 0x004E4942u};
  s.append(reinterpret_cast<const char*>(bin), 8);
  s.append(bin_stored, '\0');
  const std::uint32_t top[3] = {0x46546C67u, 2, std::uint32_t(s.size())};
  std::memcpy(&s[0], top, 12);
  return s;
}

TEST(DeclaredCounts, GlbChunks) {
  TempDir dir;
  const std::string json = R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":24}],"bufferViews":[{"buffer":0,"byteLength":24}],)"
                           R"("accessors":[{"bufferView":0,"componentType":5126,"count":2,"type":"VEC3"}]})";
  EXPECT_NO_THROW(check_declared_counts(dir.write("ok.glb", glb(json, 24, 24)), {}));
  expect_rejected(dir.write("bin.glb", glb(json, 2400, 24)), "binary chunk is truncated");
  std::string more = json;
  more.replace(more.find("\"count\":2"), 9, "\"count\":9");
  expect_rejected(dir.write("acc.glb", glb(more, 24, 24)), "more than its bufferView holds");
  expect_rejected(dir.write("magic.glb", std::string(40, 'x')), "no glTF magic");
}

TEST(DeclaredCounts, PcdPoints) {
  TempDir dir;
  const std::string head = "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS ";
  const std::string data(24, '\0');
  EXPECT_NO_THROW(check_declared_counts(dir.write("ok.pcd", head + "2\nDATA binary\n" + data), {}));
  const auto huge = dir.write("huge.pcd", head + "10000000\nDATA binary\n" + data);
  expect_rejected(huge, "truncated");
  EXPECT_THROW(read_point_cloud(huge), InputError);
  DeclaredLimits few;
  few.max_vertices = 1;
  expect_rejected(dir.write("over.pcd", head + "2\nDATA binary\n" + data), "more than the limit of 1", few);
  expect_rejected(dir.write("type.pcd", "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F Q\nWIDTH 2\nPOINTS 2\nDATA binary\n" + data),
                  "is not F, I or U");
  expect_rejected(dir.write("size.pcd", "VERSION .7\nFIELDS x y z\nSIZE 4 4 3\nTYPE F F F\nWIDTH 2\nPOINTS 2\nDATA binary\n" + data),
                  "SIZE entry '3'");
  expect_rejected(dir.write("data.pcd", head + "2\nDATA text\n" + data), "is not ascii, binary");
}

// Found by fuzz/ (fuzz_pcd): Open3D parsed a header without SIZE and TYPE lines (and a COUNT of
// "!") from uninitialised field descriptions and crashed in strtod.
TEST(DeclaredCounts, PcdFieldsNeedSizesAndTypes) {
  const auto p = std::filesystem::path(SUPPLE_SOURCE_DIR) / "tests/data/pcd_header_without_size_and_type.pcd";
  EXPECT_THROW(check_declared_counts(p, {}), InputError);
  EXPECT_THROW(read_point_cloud(p), InputError);
}

}  // namespace
}  // namespace supple

namespace supple {
namespace {

// Found by fuzz/ (fuzz_off): assimp read "OFF444444 0" as the keyword followed by counts and
// tried to allocate 7 GB; the reader now refuses a first word that is not an OFF keyword.
TEST(DeclaredCounts, OffKeywordRunningIntoCountsIsRejected) {
  const std::filesystem::path p = std::filesystem::path(SUPPLE_SOURCE_DIR) / "tests/data/off_keyword_runs_into_counts.off";
  test::expect_input_error([&] { read_mesh(p); }, p.string(), "not an OFF file");
}

}  // namespace
}  // namespace supple

namespace supple {
namespace {

// Found by fuzz/ (fuzz_ply): an ASCII PLY whose faces list 1 and 2 vertices made assimp abort
// the process (and Open3D's reader crash); such faces are refused before either reads the file.
TEST(DeclaredCounts, PlyFacesNeedThreeVerticesInRange) {
  test::TempDir dir;
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                           "element face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  EXPECT_NO_THROW(check_declared_counts(dir.write("ok.ply", head + "3 0 2 1\n3 0 1 3\n3 0 3 2\n4 1 2 3 0\n"), {}));
  expect_rejected(dir.write("short.ply", head + "1 0\n2 1 3\n3 0 3 2\n3 1 2 3\n"), "a face needs 3 or more");
  expect_rejected(dir.write("range.ply", head + "3 0 2 1\n3 0 1 9\n3 0 3 2\n3 1 2 3\n"), "refers to vertex 9 of 4");
  expect_rejected(dir.write("cut.ply", head + "3 0 2 1\n3 0 1"), "truncated or malformed");
  std::string other = head;
  other.replace(other.find("vertex_indices"), 14, "at");
  expect_rejected(dir.write("noindices.ply", other + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"), "no vertex_indices list");
  std::string bin = small_binary_ply();
  bin[bin.size() - 13] = 2;  // the face's list length
  const auto p = dir.write("short_binary.ply", bin);
  expect_rejected(p, "a face needs 3 or more");
  EXPECT_THROW(read_mesh(p), InputError);
  // the same file without its extension: assimp would still recognise it by its content
  const auto bare = dir.write("short_binary", bin);
  expect_rejected(bare, "a face needs 3 or more");
}

}  // namespace
}  // namespace supple

namespace supple {
namespace {

// Found by fuzz/ (fuzz_pts): a first line of "0555502555025" made Open3D reserve room for 5.5e11
// points; a PTS count must fit the limits and the file.
TEST(DeclaredCounts, PtsPointCount) {
  test::TempDir dir;
  EXPECT_NO_THROW(check_declared_counts(dir.write("ok.pts", "2\n0 0 0 1 2 3 4\n1 1 1 1 2 3 4\n"), {}));
  expect_rejected(dir.write("huge.pts", "0555502555025\n5020 5 21"), "more than the limit");
  expect_rejected(dir.write("cut.pts", " 1502550\n5020 5 0 "), "truncated");
  expect_rejected(dir.write("neg.pts", "-3\n0 0 0\n"), "is not a count");
  EXPECT_THROW(read_point_cloud(dir.path() / "huge.pts"), InputError);
}

}  // namespace
}  // namespace supple

namespace supple {
namespace {

// Found by fuzz/ (fuzz_ply): an ASCII face value starting with a NUL byte read as 0 here, and
// assimp's ASCII PLY parser then allocated over 2 GB on it; such a value is now malformed.
TEST(DeclaredCounts, AsciiPlyValueWithNulIsMalformed) {
  const auto p = std::filesystem::path(SUPPLE_SOURCE_DIR) / "tests/data/ply_ascii_face_with_nul.ply";
  EXPECT_THROW(check_declared_counts(p, {}), InputError);
  EXPECT_THROW(read_mesh(p), InputError);
}

}  // namespace
}  // namespace supple
