#pragma once
// Wavefront OBJ meshes, read with tinyobjloader (an order of magnitude faster than assimp's
// importer on large files). Internal to the mesh reader (io/mesh_reader.h), which checks the
// file's existence and size first. Every group and object is merged; polygons are triangulated
// by tinyobjloader's ear clipping; points and lines carry no surface and are dropped.
//
// Stricter than the format's loosest readers: a vertex line needs at least three numeric
// coordinates (no "nan", "inf" or words), and every face index must name an existing vertex
// (1-based, or negative: relative to the last vertex). Throws InputError naming the file, the
// line and the reason.
#include <filesystem>

#include "core/mesh.h"
#include "io/mesh_reader.h"

namespace supple {

Mesh read_obj_mesh(const std::filesystem::path& path, const MeshReadLimits& limits);

}  // namespace supple
