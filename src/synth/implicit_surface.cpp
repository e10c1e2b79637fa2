#include "synth/implicit_surface.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "geometry/triangle_distance.h"

namespace supple {

namespace {

double primitive_distance(const ImplicitPrimitive& q, const Vec3& p) {
  if (q.ellipsoid) {
    // scaled distance (exact on the surface, a bound elsewhere)
    const Vec3 local = q.axes.inverse() * (p - q.a);
    const double rmin = std::min({q.axes.col(0).norm(), q.axes.col(1).norm(), q.axes.col(2).norm()});
    return (local.norm() - 1.0) * rmin;
  }
  const double t = closest_segment_parameter(p, q.a, q.b);
  return (p - (q.a + t * (q.b - q.a))).norm() - (q.ra + t * (q.rb - q.ra));
}

/// Polynomial smooth minimum (blend radius k).
double smooth_min(double a, double b, double k) {
  if (k <= 0) return std::min(a, b);
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

void bounds(const ImplicitPrimitive& q, Vec3& lo, Vec3& hi) {
  if (q.ellipsoid) {
    const Vec3 r(q.axes.row(0).norm(), q.axes.row(1).norm(), q.axes.row(2).norm());
    lo = q.a - r, hi = q.a + r;
  } else {
    lo = q.a.cwiseMin(q.b) - Vec3::Constant(std::max(q.ra, q.rb));
    hi = q.a.cwiseMax(q.b) + Vec3::Constant(std::max(q.ra, q.rb));
  }
}

}  // namespace

double implicit_field(const std::vector<ImplicitPrimitive>& prims, double blend, const Vec3& p) {
  double v = std::numeric_limits<double>::infinity();
  for (const ImplicitPrimitive& q : prims) v = std::isinf(v) ? primitive_distance(q, p) : smooth_min(v, primitive_distance(q, p), blend);
  return v;
}

Mesh mesh_implicit_surface(const std::vector<ImplicitPrimitive>& prims, const ImplicitSurfaceOptions& o) {
  SUPPLE_CHECK(!prims.empty(), "mesh_implicit_surface: no primitives");
  SUPPLE_CHECK(o.voxel > 0 && o.blend >= 0, "mesh_implicit_surface: voxel must be > 0, blend >= 0");
  openvdb::initialize();
  const float background = float(3 * o.voxel + o.blend);
  openvdb::FloatGrid::Ptr grid = openvdb::FloatGrid::create(background);
  grid->setTransform(openvdb::math::Transform::createLinearTransform(o.voxel));
  grid->setGridClass(openvdb::GRID_LEVEL_SET);
  auto acc = grid->getAccessor();
  // Every primitive updates the voxels of its box (widened by the blend and the band) in a
  // fixed order, so the field, and the mesh, are deterministic.
  const double margin = o.blend + 3 * o.voxel;
  for (const ImplicitPrimitive& q : prims) {
    Vec3 lo, hi;
    bounds(q, lo, hi);
    lo -= Vec3::Constant(margin);
    hi += Vec3::Constant(margin);
    const openvdb::Coord c0(int(std::floor(lo.x() / o.voxel)), int(std::floor(lo.y() / o.voxel)), int(std::floor(lo.z() / o.voxel)));
    const openvdb::Coord c1(int(std::ceil(hi.x() / o.voxel)), int(std::ceil(hi.y() / o.voxel)), int(std::ceil(hi.z() / o.voxel)));
    for (int x = c0.x(); x <= c1.x(); ++x)
      for (int y = c0.y(); y <= c1.y(); ++y)
        for (int z = c0.z(); z <= c1.z(); ++z) {
          const openvdb::Coord ijk(x, y, z);
          const double d = primitive_distance(q, Vec3(x, y, z) * o.voxel);
          float value;
          const bool active = acc.probeValue(ijk, value);
          const double v = active ? smooth_min(value, d, o.blend) : d;
          acc.setValue(ijk, float(std::clamp(v, -1e3, double(background))));
        }
  }
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> tris;
  std::vector<openvdb::Vec4I> quads;
  openvdb::tools::volumeToMesh(*grid, points, tris, quads, 0.0, 0.0);
  Mesh m;
  m.vertices.reserve(points.size());
  for (const auto& p : points) m.vertices.emplace_back(p.x(), p.y(), p.z());
  for (const auto& t : tris) m.faces.push_back({int(t[0]), int(t[2]), int(t[1])});
  for (const auto& q : quads) {
    m.faces.push_back({int(q[0]), int(q[2]), int(q[1])});
    m.faces.push_back({int(q[0]), int(q[3]), int(q[2])});
  }
  return m;
}

}  // namespace supple
