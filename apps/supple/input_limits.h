#pragma once
// Resource limits on input files, shared by every command that reads meshes or point clouds:
// --max-vertices (also the most points of a cloud), --max-faces, --max-file-mb. An input over a
// limit (declared in its header or found while reading) fails with an error naming the file.
#include <CLI/CLI.hpp>
#include <cstdint>

#include "io/mesh_reader.h"
#include "io/point_cloud_reader.h"

namespace supple::cli {

struct InputLimits {
  std::uint64_t max_vertices = MeshReadLimits{}.max_vertices;
  std::uint64_t max_faces = MeshReadLimits{}.max_faces;
  std::uint64_t max_file_mb = MeshReadLimits{}.max_file_bytes >> 20;

  MeshReadLimits mesh() const { return {max_file_mb << 20, max_vertices, max_faces}; }
  PointReadLimits points() const { return {max_file_mb << 20, max_vertices}; }
};

inline void add_input_limit_options(CLI::App* cmd, InputLimits& l) {
  cmd->add_option("--max-vertices", l.max_vertices, "refuse inputs with more vertices (or points)")->check(CLI::PositiveNumber);
  cmd->add_option("--max-faces", l.max_faces, "refuse inputs with more faces")->check(CLI::PositiveNumber);
  cmd->add_option("--max-file-mb", l.max_file_mb, "refuse input files larger than this many MiB")->check(CLI::Range(1, 1 << 22));
}

}  // namespace supple::cli
