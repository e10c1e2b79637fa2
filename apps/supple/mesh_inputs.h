#pragma once
// Expands CLI inputs (files and directories) into a sorted list of mesh files.
#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "core/errors.h"
#include "io/file_access.h"

namespace supple::cli {

inline bool is_mesh_file(const std::filesystem::path& p) {
  static const std::set<std::string> ext = {".obj", ".ply", ".off", ".stl", ".gltf", ".glb",
                                             ".xyz", ".xyzn", ".pts", ".pcd"};
  return ext.count(lower_extension(p)) > 0;
}

/// Files are taken as given; directories are searched recursively for mesh files.
inline std::vector<std::filesystem::path> collect_mesh_files(const std::vector<std::string>& inputs) {
  std::vector<std::filesystem::path> out;
  for (const std::string& in : inputs) {
    const std::filesystem::path p(in);
    if (std::filesystem::is_directory(p)) {
      std::vector<std::filesystem::path> found;
      for (const auto& e : std::filesystem::recursive_directory_iterator(p))
        if (e.is_regular_file() && is_mesh_file(e.path())) found.push_back(e.path());
      if (found.empty()) throw InputError(in, "directory holds no mesh files");
      std::sort(found.begin(), found.end());
      out.insert(out.end(), found.begin(), found.end());
    } else {
      out.push_back(p);
    }
  }
  return out;
}

/// A short display name: the parent directory for files named mesh.*, else the file stem.
inline std::string mesh_display_name(const std::filesystem::path& p) {
  return p.stem() == "mesh" && p.has_parent_path() ? p.parent_path().filename().string() : p.stem().string();
}

}  // namespace supple::cli
