#pragma once
// Mesh input: OBJ (tinyobjloader, io/obj_reader.h), PLY (ASCII and binary), OFF, STL (ASCII
// and binary), glTF / GLB (assimp). Polygons are triangulated; all meshes of a scene are merged
// (node transforms applied, except to skinned meshes, which stay in their bind space as glTF
// prescribes). Coordinates are the file's own ("input coordinates").
//
// Throws InputError (naming the file and the reason) for: a missing or unreadable file, an
// unknown or corrupt format, a file over the limits, non-finite coordinates, face indices out
// of range, and a file without triangles. Degenerate and duplicate faces, several components,
// holes, non-manifold edges and flipped normals are accepted as they are.
#include <cstdint>
#include <filesystem>
#include <optional>

#include "core/mesh.h"
#include "core/skeleton.h"

namespace supple {

struct MeshReadLimits {
  std::uintmax_t max_file_bytes = std::uintmax_t(4) << 30;  ///< 4 GiB
  std::size_t max_vertices = 50'000'000;
  std::size_t max_faces = 100'000'000;
};

struct MeshAsset {
  Mesh mesh;
  /// Joints of the file's skin in bind pose (glTF / GLB, or any skinned format assimp reads):
  /// every bone that carries weights, parents from the node tree. Empty when the file has no skin.
  std::optional<Skeleton> skin;
};

MeshAsset read_mesh_asset(const std::filesystem::path& path, const MeshReadLimits& limits = {});

/// The mesh alone.
Mesh read_mesh(const std::filesystem::path& path, const MeshReadLimits& limits = {});

}  // namespace supple
