#include "io/obj_reader.h"

#include <tiny_obj_loader.h>

#include <cerrno>
#include <cstdlib>
#include <string_view>

#include "core/errors.h"
#include "io/file_access.h"

namespace supple {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/// Splits a line (without its keyword) into whitespace-separated tokens.
template <class F>
void for_each_token(std::string_view rest, F&& f) {
  std::size_t i = 0;
  while (i < rest.size()) {
    while (i < rest.size() && is_space(rest[i])) ++i;
    std::size_t j = i;
    while (j < rest.size() && !is_space(rest[j])) ++j;
    if (j > i) f(rest.substr(i, j - i));
    i = j;
  }
}

bool is_number(std::string_view t) {
  if (t.empty()) return false;
  bool digit = false;
  for (char c : t) {
    if (c >= '0' && c <= '9') digit = true;
    else if (c != '+' && c != '-' && c != '.' && c != 'e' && c != 'E') return false;
  }
  return digit;
}

/// What tinyobjloader passes over silently: non-numeric coordinates (it reads them as 0) and
/// face indices out of range (it drops those faces).
void check_obj_text(const std::string& text, const std::string& file, const MeshReadLimits& limits) {
  std::size_t vertices = 0, faces = 0, line_no = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    // lines end at \n, \r\n or a lone \r, as tinyobjloader splits them
    std::size_t end = text.find_first_of("\r\n", start);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + start, end - start);
    start = end + (end + 1 < text.size() && text[end] == '\r' && text[end + 1] == '\n' ? 2 : 1);
    ++line_no;
    std::size_t k = 0;
    while (k < line.size() && is_space(line[k])) ++k;
    line.remove_prefix(k);
    if (line.size() < 2 || !is_space(line[1]) || (line[0] != 'v' && line[0] != 'f')) continue;
    const auto where = [&] { return "line " + std::to_string(line_no) + ": "; };
    if (line[0] == 'v') {
      int n = 0;
      for_each_token(line.substr(2), [&](std::string_view t) {
        if (n < 3 && !is_number(t))
          throw InputError(file, where() + "non-finite or non-numeric vertex coordinate '" + std::string(t.substr(0, 32)) + "'");
        ++n;
      });
      if (n < 3) throw InputError(file, where() + "a vertex needs three coordinates");
      if (++vertices > limits.max_vertices)
        throw InputError(file, "more than " + std::to_string(limits.max_vertices) + " vertices");
      continue;
    }
    for_each_token(line.substr(2), [&](std::string_view t) {
      const std::string index(t.substr(0, t.find('/')));
      char* stop = nullptr;
      errno = 0;
      const long i = std::strtol(index.c_str(), &stop, 10);
      if (index.empty() || *stop != '\0') throw InputError(file, where() + "face index '" + index.substr(0, 32) + "' is not an integer");
      const bool out_of_range = errno == ERANGE || i == 0 || (i > 0 && std::size_t(i) > vertices) ||
                                (i < 0 && (i < -long(limits.max_vertices) || std::size_t(-i) > vertices));
      if (out_of_range)
        throw InputError(file, where() + "face refers to vertex " + index.substr(0, 32) + " of " + std::to_string(vertices));
    });
    if (++faces > limits.max_faces) throw InputError(file, "more than " + std::to_string(limits.max_faces) + " faces");
  }
}

}  // namespace

Mesh read_obj_mesh(const std::filesystem::path& path, const MeshReadLimits& limits) {
  const std::string file = path.string();
  const std::string text = read_file_bytes(path);
  check_obj_text(text, file, limits);

  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text, "", config)) {
    std::string why = reader.Error();
    if (const auto nl = why.find('\n'); nl != std::string::npos) why.resize(nl);
    throw InputError(file, "cannot parse OBJ: " + (why.empty() ? std::string("unknown error") : why));
  }
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  Mesh m;
  m.vertices.reserve(attrib.vertices.size() / 3);
  for (std::size_t k = 0; k + 2 < attrib.vertices.size(); k += 3) {
    const Vec3 v(attrib.vertices[k], attrib.vertices[k + 1], attrib.vertices[k + 2]);
    if (!v.allFinite()) throw InputError(file, "vertex " + std::to_string(k / 3) + " has a non-finite coordinate");
    m.vertices.push_back(v);
  }
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    std::size_t offset = 0;
    for (const auto n : shape.mesh.num_face_vertices) {
      if (n == 3) {
        Triangle t;
        for (int k = 0; k < 3; ++k) {
          const int v = shape.mesh.indices[offset + k].vertex_index;
          if (v < 0 || std::size_t(v) >= m.vertices.size())
            throw InputError(file, "face refers to vertex " + std::to_string(v + 1) + " of " + std::to_string(m.vertices.size()));
          t[k] = v;
        }
        m.faces.push_back(t);
      }
      offset += n;
    }
  }
  if (m.faces.empty()) throw InputError(file, "no triangle faces (the file holds no surface)");
  return m;
}

}  // namespace supple
