#pragma once
// Skeleton JSON, the schema of ../shared/realdata/*/skeleton.json and of the generator:
//   {"category": "...", "joints": [{"name", "parent", "pos": [x, y, z], "weighted"}], ...}
// parent is an index into joints, -1 for a root; pos in the mesh's own coordinates.
#include <filesystem>
#include <string>

#include "core/skeleton.h"

namespace supple {

/// Throws InputError naming the file for: missing file, invalid JSON, missing or mistyped
/// fields, non-finite positions, parents out of range or forming a cycle.
Skeleton read_skeleton_json(const std::filesystem::path& path);

/// Parses skeleton JSON text; `name` is used in error messages.
Skeleton parse_skeleton_json(const std::string& text, const std::string& name);

/// Pretty-printed JSON text (2-space indent).
std::string encode_skeleton_json(const Skeleton& skeleton);

}  // namespace supple
