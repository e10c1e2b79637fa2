#include "synth/makehuman_clothes.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "synth/obj_fan_triangles.h"

namespace supple {

namespace {

std::string kind_of(const std::string& item) {
  if (item.rfind("shoes", 0) == 0) return "shoes";
  if (item.rfind("fedora", 0) == 0 || item.rfind("hat", 0) == 0) return "hat";
  return "suit";
}

/// The .mhclo's anchors, scales and hidden vertices; the mesh's file name into `obj`.
void read_mhclo(const std::filesystem::path& path, std::size_t base_vertices, ClothesProxy& p, std::string& obj) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "cannot open");
  const auto fail = [&](int line, const std::string& why) {
    throw InputError(path.string(), "line " + std::to_string(line) + ": " + why);
  };
  const auto check_index = [&](int line, long v) {
    if (v < 0 || std::size_t(v) >= base_vertices) fail(line, "base vertex " + std::to_string(v) + " out of range");
    return int(v);
  };
  enum class Section { header, verts, hidden } section = Section::header;  // where numbers go
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (text.empty() || text[0] == '#') continue;
    std::istringstream ls(text);
    // numbers belong to the last "verts" or "delete_verts" line, keywords may come between
    const char c = text[0];
    const bool numbers = std::isdigit(static_cast<unsigned char>(c)) || c == ' ' || c == '-';
    if (numbers && section == Section::header) fail(line, "numbers before any verts or delete_verts line");
    if (numbers && section == Section::verts) {
      std::vector<double> f;
      double x;
      while (ls >> x) f.push_back(x);
      ClothesProxy::Anchor a;
      if (f.size() == 1) {
        a.vertex.fill(check_index(line, long(f[0])));
        a.weight = {1, 0, 0};
      } else if (f.size() == 9) {
        for (int k = 0; k < 3; ++k) a.vertex[k] = check_index(line, long(f[k])), a.weight[k] = f[3 + k];
        a.offset = Vec3(f[6], f[7], f[8]);
      } else {
        fail(line, "expected 1 or 9 numbers per vertex");
      }
      p.anchors.push_back(a);
      continue;
    }
    if (numbers) {
      std::string tok;
      long prev = -1;
      bool range = false;
      while (ls >> tok) {
        if (tok == "-") {
          if (prev < 0) fail(line, "range without a start");
          range = true;
          continue;
        }
        long v;
        try {
          v = std::stol(tok);
        } catch (const std::exception&) {
          fail(line, "bad vertex index '" + tok + "'");
        }
        check_index(line, v);
        if (range)
          for (long k = prev + 1; k <= v; ++k) p.hidden.push_back(int(k));
        else
          p.hidden.push_back(int(v));
        prev = v, range = false;
      }
      continue;
    }
    std::string key;
    ls >> key;
    if (key == "obj_file") ls >> obj;
    else if (key == "verts") section = Section::verts;
    else if (key == "delete_verts") section = Section::hidden;
    else if (key == "x_scale" || key == "y_scale" || key == "z_scale") {
      ClothesProxy::AxisScale& s = p.scale[key[0] - 'x'];
      long a, b;
      if (!(ls >> a >> b >> s.reference) || !(s.reference > 0)) fail(line, "bad " + key);
      s.a = check_index(line, a), s.b = check_index(line, b);
    }
  }
  if (obj.empty()) throw InputError(path.string(), "no obj_file");
  if (p.anchors.empty()) throw InputError(path.string(), "no vertices");
}

void read_proxy_mesh(const std::filesystem::path& path, ClothesProxy& p) {
  tinyobj::ObjReaderConfig cfg;
  cfg.triangulate = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path.string(), cfg)) throw InputError(path.string(), "cannot read: " + reader.Error());
  const std::size_t n = reader.GetAttrib().vertices.size() / 3;
  if (n != p.anchors.size())
    throw InputError(path.string(), std::to_string(n) + " vertices, but its .mhclo fits " + std::to_string(p.anchors.size()));
  for (const auto& shape : reader.GetShapes()) append_fan_triangles(shape.mesh, n, path.string(), p.faces);
  if (p.faces.empty()) throw InputError(path.string(), "no faces");
}

/// A frame of three points: two edges and a normal as long as the square root of their
/// parallelogram's area (so it scales with them). False when the points are nearly collinear.
bool frame_of(const Vec3& a, const Vec3& b, const Vec3& c, Mat3& f) {
  const Vec3 e1 = b - a, e2 = c - a, n = e1.cross(e2);
  const double area = n.norm();
  if (!(area > 1e-6 * e1.norm() * e2.norm()) || !(area > 0)) return false;
  f.col(0) = e1, f.col(1) = e2, f.col(2) = n / std::sqrt(area);
  return true;
}

}  // namespace

std::vector<ClothesProxy> load_clothes(const std::filesystem::path& dir, std::size_t base_vertices) {
  if (!std::filesystem::is_directory(dir)) throw InputError(dir.string(), "clothes directory not found");
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.path().extension() == ".mhclo") files.push_back(e.path());
  std::sort(files.begin(), files.end());  // a fixed order, whatever the file system's
  std::vector<ClothesProxy> out;
  for (const auto& f : files) {
    ClothesProxy p;
    p.name = f.stem().string();
    p.kind = kind_of(f.parent_path().filename().string());
    std::string obj;
    read_mhclo(f, base_vertices, p, obj);
    read_proxy_mesh(f.parent_path() / obj, p);
    out.push_back(std::move(p));
  }
  if (out.empty()) throw InputError(dir.string(), "no .mhclo files");
  return out;
}

std::vector<Vec3> fit_clothes(const ClothesProxy& p, const std::vector<Vec3>& rest, const std::vector<Vec3>& posed) {
  SUPPLE_CHECK(rest.size() == posed.size(), "fit_clothes: rest and posed vertices differ in number");
  Vec3 scale;
  for (int k = 0; k < 3; ++k) scale[k] = std::abs(rest[p.scale[k].a][k] - rest[p.scale[k].b][k]) / p.scale[k].reference;
  std::vector<Vec3> out;
  out.reserve(p.anchors.size());
  for (const ClothesProxy::Anchor& a : p.anchors) {
    const Vec3 offset = a.offset.cwiseProduct(scale);
    Vec3 x = Vec3::Zero();
    for (int k = 0; k < 3; ++k) x += a.weight[k] * posed[a.vertex[k]];
    Mat3 fr, fp;
    if (frame_of(rest[a.vertex[0]], rest[a.vertex[1]], rest[a.vertex[2]], fr) &&
        frame_of(posed[a.vertex[0]], posed[a.vertex[1]], posed[a.vertex[2]], fp))
      x += fp * fr.inverse() * offset;  // the offset's coordinates in the anchor's frame, posed
    else
      x += offset;
    out.push_back(x);
  }
  return out;
}

}  // namespace supple
