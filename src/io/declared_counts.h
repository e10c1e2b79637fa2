#pragma once
// Element counts that a file's header declares, checked against the file's size and the reader's
// limits before any parser allocates for them, so a hostile header fails with a clear error
// instead of exhausting memory. Formats: PLY (every element; and every face lists 3 or more
// vertices, all in range: assimp aborts and Open3D crashes on shorter faces), binary STL (facet
// count), glTF / GLB (buffers, buffer views, accessors), PCD and PTS (points). (ASCII OFF counts are
// checked by the mesh reader, which reads that header anyway.)
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace supple {

/// What a PLY header declares.
struct PlyHeader {
  enum class Format { ascii, binary_little_endian, binary_big_endian };
  struct Property {
    std::string name, type;  ///< type: of the scalar, or of a list's items
    std::string count_type;  ///< a list's length type; empty for a scalar
  };
  struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::uint64_t min_record_bytes = 0;  ///< fewest bytes one record can take (lists empty)
    std::vector<Property> properties;
  };
  Format format = Format::ascii;
  std::vector<Element> elements;
  std::uint64_t header_bytes = 0;  ///< bytes up to and including the end_header line

  /// Count of the named element, 0 when absent.
  std::uint64_t count(const std::string& name) const;
};

/// Parses a PLY header. Throws InputError naming the file for: no "ply" magic, an unknown
/// format, a malformed element or property line, a header without end_header in its first
/// 64 KiB.
PlyHeader read_ply_header(const std::filesystem::path& path);

struct DeclaredLimits {
  std::uint64_t max_vertices = 50'000'000;  ///< vertices, or points of a point cloud
  std::uint64_t max_faces = 100'000'000;
  /// The file must hold a surface: a PLY then needs vertices with x, y, z, at least 3 of them,
  /// and a face (assimp crashes on some headers without them; fuzzing finding:
  /// tests/data/ply_no_vertices_no_faces.ply). Point clouds leave it false.
  bool surface = false;
};

/// Checks the counts the header of `path` declares (format: the lower-case extension, or PLY /
/// GLB by their magic words when the extension names none of these, as assimp sniffs; others
/// pass): each must fit in the bytes the file has and stay within the limits. Throws InputError
/// naming the file and the count that does not fit.
void check_declared_counts(const std::filesystem::path& path, const DeclaredLimits& limits);

}  // namespace supple
