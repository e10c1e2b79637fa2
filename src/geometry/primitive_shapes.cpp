#include "geometry/primitive_shapes.h"

#include <cmath>
#include <map>

#include "core/errors.h"

namespace supple {

Mesh make_icosphere(int level, const Vec3& center, double radius) {
  SUPPLE_CHECK(level >= 0 && level <= 9, "make_icosphere: level must be in [0, 9]");
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (Vec3& p : v) p.normalize();
  std::vector<Triangle> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                             {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                             {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                             {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return mid[key] = int(v.size()) - 1;
    };
    std::vector<Triangle> g;
    g.reserve(f.size() * 4);
    for (const Triangle& tri : f) {
      const int a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), c = midpoint(tri[2], tri[0]);
      g.push_back({tri[0], a, c});
      g.push_back({tri[1], b, a});
      g.push_back({tri[2], c, b});
      g.push_back({a, b, c});
    }
    f.swap(g);
  }
  Mesh m;
  m.faces = std::move(f);
  for (const Vec3& p : v) m.vertices.push_back(center + radius * p);
  return m;
}

Mesh make_uv_sphere(int rings, int segments, double radius, double bump) {
  SUPPLE_CHECK(rings >= 2 && segments >= 3, "make_uv_sphere: need rings >= 2 and segments >= 3");
  Mesh m;
  auto point = [&](double theta, double phi) {
    const double r = radius * (1.0 + bump * std::sin(5 * theta) * std::cos(7 * phi));
    return Vec3(r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi), r * std::cos(theta));
  };
  m.vertices.push_back(point(0, 0));
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j) m.vertices.push_back(point(M_PI * i / rings, 2 * M_PI * j / segments));
  m.vertices.push_back(point(M_PI, 0));
  const int south = int(m.vertices.size()) - 1;
  auto idx = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) m.faces.push_back({0, idx(1, j), idx(1, j + 1)});
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      m.faces.push_back({idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)});
      m.faces.push_back({idx(i, j), idx(i + 1, j + 1), idx(i, j + 1)});
    }
  for (int j = 0; j < segments; ++j) m.faces.push_back({south, idx(rings - 1, j + 1), idx(rings - 1, j)});
  return m;
}

Mesh make_cylinder(const CylinderOptions& o) {
  SUPPLE_CHECK(o.segments >= 3 && o.stacks >= 1 && o.radius > 0 && o.axis.norm() > 0,
               "make_cylinder: invalid options");
  const Vec3 w = o.axis.normalized();
  const Vec3 helper = std::abs(w.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 u = w.cross(helper).normalized(), v = w.cross(u);
  Mesh m;
  for (int i = 0; i <= o.stacks; ++i)
    for (int j = 0; j < o.segments; ++j) {
      const double a = 2 * M_PI * j / o.segments;
      m.vertices.push_back(o.base + o.axis * (double(i) / o.stacks) + o.radius * (std::cos(a) * u + std::sin(a) * v));
    }
  auto idx = [&](int i, int j) { return i * o.segments + (j % o.segments); };
  for (int i = 0; i < o.stacks; ++i)
    for (int j = 0; j < o.segments; ++j) {
      m.faces.push_back({idx(i, j), idx(i, j + 1), idx(i + 1, j + 1)});
      m.faces.push_back({idx(i, j), idx(i + 1, j + 1), idx(i + 1, j)});
    }
  if (o.capped) {
    const int c0 = int(m.vertices.size());
    m.vertices.push_back(o.base);
    m.vertices.push_back(o.base + o.axis);
    for (int j = 0; j < o.segments; ++j) {
      m.faces.push_back({c0, idx(0, j + 1), idx(0, j)});
      m.faces.push_back({c0 + 1, idx(o.stacks, j), idx(o.stacks, j + 1)});
    }
  }
  return m;
}

void append_mesh(Mesh& a, const Mesh& b) {
  const int offset = int(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (const Triangle& t : b.faces) a.faces.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

Mesh compact_mesh(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces) {
  std::vector<int> map(vertices.size(), -1);
  Mesh m;
  for (const Triangle& t : faces) {
    Triangle u;
    for (int k = 0; k < 3; ++k) {
      if (map[t[k]] < 0) map[t[k]] = int(m.vertices.size()), m.vertices.push_back(vertices[t[k]]);
      u[k] = map[t[k]];
    }
    m.faces.push_back(u);
  }
  return m;
}

}  // namespace supple
