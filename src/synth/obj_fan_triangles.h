#pragma once
// The faces of a tinyobj mesh (read with triangulate = false, as MakeHuman's quads are) as
// triangle fans, for the MakeHuman base mesh and its clothes proxies (internal to synth).
#include <tiny_obj_loader.h>

#include <string>
#include <vector>

#include "core/errors.h"
#include "core/mesh.h"

namespace supple {

/// Appends each face of `mesh` as the fan (0, k, k + 1) to `out`. Throws InputError naming
/// `file` for a vertex index outside [0, vertices).
inline void append_fan_triangles(const tinyobj::mesh_t& mesh, std::size_t vertices, const std::string& file,
                                 std::vector<Triangle>& out) {
  const auto index = [&](std::size_t i) {
    const int v = mesh.indices[i].vertex_index;
    if (v < 0 || std::size_t(v) >= vertices)
      throw InputError(file, "face refers to vertex " + std::to_string(v + 1) + " of " + std::to_string(vertices));
    return v;
  };
  std::size_t off = 0;
  for (unsigned char n : mesh.num_face_vertices) {
    for (int k = 1; k + 1 < n; ++k) out.push_back({index(off), index(off + k), index(off + k + 1)});
    off += n;
  }
}

}  // namespace supple
