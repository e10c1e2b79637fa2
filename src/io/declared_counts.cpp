#include "io/declared_counts.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/errors.h"
#include "io/file_access.h"

namespace supple {

namespace {

using u128 = unsigned __int128;

std::uint64_t file_bytes(const std::filesystem::path& path) {
  std::error_code ec;
  const auto n = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path.string(), "cannot read the file size");
  return n;
}

/// A count token of a header: a decimal integer in [0, 2^63).
bool parse_count(const std::string& token, std::uint64_t& out) {
  if (token.empty() || token.size() > 18 || token.find_first_not_of("0123456789") != std::string::npos) return false;
  out = std::stoull(token);
  return true;
}

std::uint64_t ply_scalar_bytes(const std::string& type) {
  static const std::map<std::string, std::uint64_t> sizes = {
      {"char", 1},  {"uchar", 1},  {"int8", 1},   {"uint8", 1},  {"short", 2},   {"ushort", 2},
      {"int16", 2}, {"uint16", 2}, {"int", 4},    {"uint", 4},   {"int32", 4},   {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

void check_count(const std::string& file, const char* what, std::uint64_t count, std::uint64_t limit) {
  if (count > limit)
    throw InputError(file, "declares " + std::to_string(count) + " " + what + ", more than the limit of " +
                               std::to_string(limit));
}

void check_ply_faces(const std::filesystem::path& path, const PlyHeader& h);

void check_ply_surface(const std::string& file, const PlyHeader& h) {
  bool x = false, y = false, z = false;
  for (const PlyHeader::Element& e : h.elements)
    if (e.name == "vertex")
      for (const PlyHeader::Property& p : e.properties) x |= p.name == "x", y |= p.name == "y", z |= p.name == "z";
  if (!(x && y && z)) throw InputError(file, "PLY vertices lack x, y or z coordinates");
  if (h.count("vertex") < 3 || h.count("face") == 0)
    throw InputError(file, "PLY declares " + std::to_string(h.count("vertex")) + " vertices and " +
                               std::to_string(h.count("face")) + " faces: no surface");
}

void check_ply(const std::filesystem::path& path, const DeclaredLimits& limits) {
  const std::string file = path.string();
  const PlyHeader h = read_ply_header(path);
  check_count(file, "vertices", h.count("vertex"), limits.max_vertices);
  check_count(file, "faces", h.count("face"), limits.max_faces);
  const std::uint64_t size = file_bytes(path), body = size - std::min(size, h.header_bytes);
  u128 need = 0;
  for (const PlyHeader::Element& e : h.elements) need += u128(e.count) * e.min_record_bytes;
  if (need > body)
    throw InputError(file, "truncated: the header declares at least " + std::to_string(std::uint64_t(std::min<u128>(need, ~0ull))) +
                               " bytes of elements, the file has " + std::to_string(body));
  if (h.count("face") > 0) check_ply_faces(path, h);
  if (limits.surface) check_ply_surface(file, h);
}

/// Successive values of a PLY body, ASCII or binary.
class PlyValues {
 public:
  PlyValues(const std::filesystem::path& path, const PlyHeader& h) : in_(path, std::ios::binary), format_(h.format) {
    in_.seekg(std::streamoff(h.header_bytes));
  }
  /// The next value of a scalar type; false at the end of the data or on a malformed value.
  bool next(const std::string& type, double& v) {
    if (format_ == PlyHeader::Format::ascii) {
      std::string token;
      if (!(in_ >> token)) return false;
      char* end = nullptr;
      v = std::strtod(token.c_str(), &end);
      return end == token.c_str() + token.size() && !token.empty();  // all of it: no NUL inside
    }
    unsigned char b[8];
    const std::size_t n = ply_scalar_bytes(type);
    if (!in_.read(reinterpret_cast<char*>(b), std::streamsize(n))) return false;
    if (format_ == PlyHeader::Format::binary_big_endian) std::reverse(b, b + n);
    auto as = [&](auto x) {
      std::memcpy(&x, b, sizeof x);
      return double(x);
    };
    if (type == "char" || type == "int8") v = as(std::int8_t());
    else if (type == "uchar" || type == "uint8") v = as(std::uint8_t());
    else if (type == "short" || type == "int16") v = as(std::int16_t());
    else if (type == "ushort" || type == "uint16") v = as(std::uint16_t());
    else if (type == "int" || type == "int32") v = as(std::int32_t());
    else if (type == "uint" || type == "uint32") v = as(std::uint32_t());
    else if (type == "float" || type == "float32") v = as(float());
    else v = as(double());
    return true;
  }
  /// Skips `bytes` bytes of a binary body.
  void skip(std::uint64_t bytes) { in_.seekg(std::streamoff(bytes), std::ios::cur); }
  bool binary() const { return format_ != PlyHeader::Format::ascii; }

 private:
  std::ifstream in_;
  PlyHeader::Format format_;
};

/// Every face lists at least 3 vertices, each an index below the vertex count. Elements after
/// the faces are not read.
void check_ply_faces(const std::filesystem::path& path, const PlyHeader& h) {
  const std::string file = path.string();
  const std::uint64_t vertices = h.count("vertex");
  for (const PlyHeader::Element& e : h.elements)
    if (e.name == "face" && std::none_of(e.properties.begin(), e.properties.end(), [](const PlyHeader::Property& p) {
          return !p.count_type.empty() && (p.name == "vertex_indices" || p.name == "vertex_index");
        }))
      throw InputError(file, "PLY faces have no vertex_indices list");
  PlyValues values(path, h);
  for (const PlyHeader::Element& e : h.elements) {
    const bool faces = e.name == "face";
    const bool fixed = std::all_of(e.properties.begin(), e.properties.end(), [](const PlyHeader::Property& p) { return p.count_type.empty(); });
    if (!faces && fixed && values.binary()) {  // records of a fixed size: no need to read them
      values.skip(e.count * e.min_record_bytes);
      continue;
    }
    for (std::uint64_t r = 0; r < e.count; ++r)
      for (const PlyHeader::Property& p : e.properties) {
        double v = 0;
        if (p.count_type.empty()) {
          if (!values.next(p.type, v)) throw InputError(file, "truncated or malformed PLY " + e.name + " " + std::to_string(r));
          continue;
        }
        if (!values.next(p.count_type, v) || !(v >= 0) || v != std::floor(v) || v > 1e6)
          throw InputError(file, "malformed list length in PLY " + e.name + " " + std::to_string(r));
        const bool indices = faces && (p.name == "vertex_indices" || p.name == "vertex_index");
        if (indices && v < 3)
          throw InputError(file, "PLY face " + std::to_string(r) + " lists " + std::to_string(int(v)) + " vertices; a face needs 3 or more");
        for (std::uint64_t k = 0, n = std::uint64_t(v); k < n; ++k) {
          double idx = 0;
          if (!values.next(p.type, idx)) throw InputError(file, "truncated or malformed PLY " + e.name + " " + std::to_string(r));
          if (indices && !(idx >= 0 && double(idx) < double(vertices)))
            throw InputError(file, "PLY face " + std::to_string(r) + " refers to vertex " + std::to_string(std::int64_t(idx)) +
                                       " of " + std::to_string(vertices));
        }
      }
    if (faces) return;
  }
}

void check_stl(const std::filesystem::path& path, const DeclaredLimits& limits) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  char head[84] = {};
  in.read(head, sizeof head);
  if (in.gcount() < 84) return;  // too short for binary STL; the parser judges it as ASCII
  std::string start(head, 80);
  std::uint32_t n = 0;
  std::memcpy(&n, head + 80, 4);
  const std::uint64_t size = file_bytes(path);
  const auto first = start.find_first_not_of(" \t\r\n");
  // ASCII, unless the facet count matches the size exactly (binary files may start with "solid")
  if (first != std::string::npos && start.compare(first, 5, "solid") == 0 && u128(n) * 50 + 84 != size) return;
  check_count(file, "facets", n, limits.max_faces);
  if (u128(n) * 50 + 84 > size)
    throw InputError(file, "truncated: binary STL declares " + std::to_string(n) + " facets, the file holds " +
                               std::to_string((size - 84) / 50));
}

void check_pcd(const std::filesystem::path& path, const DeclaredLimits& limits) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  std::string line, data;
  std::uint64_t points = 0, record = 0, fields = 0, header = 0;
  bool have_points = false;
  std::uint64_t width = 0, height = 1;
  std::vector<std::uint64_t> sizes, counts;
  std::size_t names = 0, types = 0;
  bool have_counts = false;
  while (header < (1u << 16) && std::getline(in, line)) {
    header += line.size() + 1;
    std::istringstream words(line);
    std::string key, token;
    words >> key;
    if (key == "FIELDS") {
      while (words >> token) ++names;
    } else if (key == "TYPE") {
      while (words >> token) {
        if (token != "F" && token != "I" && token != "U") throw InputError(file, "PCD TYPE '" + token.substr(0, 16) + "' is not F, I or U");
        ++types;
      }
    } else if (key == "SIZE" || key == "COUNT") {
      auto& v = key == "SIZE" ? sizes : counts;
      have_counts |= key == "COUNT";
      std::uint64_t x;
      while (words >> token) {
        if (!parse_count(token, x) || x == 0 || (key == "SIZE" && x != 1 && x != 2 && x != 4 && x != 8) || x > 4096)
          throw InputError(file, "PCD " + key + " entry '" + token.substr(0, 16) + "' is not valid");
        v.push_back(x);
      }
    } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      std::uint64_t x = 0;
      if (!(words >> token) || !parse_count(token, x)) throw InputError(file, "PCD " + key + " is not a count");
      if (key == "WIDTH") width = x;
      else if (key == "HEIGHT") height = x;
      else points = x, have_points = true;
    } else if (key == "DATA") {
      words >> data;
      break;
    }
  }
  if (data.empty()) return;  // no complete header: the parser reports it
  // Open3D reads fields without a size or type from uninitialised memory
  if (names == 0 || sizes.size() != names || types != names || (have_counts && counts.size() != names))
    throw InputError(file, "PCD header: FIELDS, SIZE, TYPE and COUNT must list the same number of entries");
  if (data != "ascii" && data != "binary" && data != "binary_compressed")
    throw InputError(file, "PCD DATA '" + data.substr(0, 16) + "' is not ascii, binary or binary_compressed");
  if (!have_points) points = std::uint64_t(std::min<u128>(u128(width) * height, ~0ull));
  check_count(file, "points", points, limits.max_vertices);
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    record += sizes[k] * (k < counts.size() ? counts[k] : 1);
    fields += k < counts.size() ? counts[k] : 1;
  }
  const std::uint64_t size = file_bytes(path), body = size - std::min(size, header);
  const u128 need = data == "binary" ? u128(points) * record : data == "ascii" ? u128(points) * 2 * fields : 0;
  if (need > body) throw InputError(file, "truncated: PCD declares " + std::to_string(points) + " points");
}

/// PTS: the first line is the point count, which the reader reserves room for.
void check_pts(const std::filesystem::path& path, const DeclaredLimits& limits) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  std::string token;
  if (!(in >> token)) return;
  if (token[0] == '-' || token[0] == '+') throw InputError(file, "PTS point count \"" + token.substr(0, 20) + "\" is not a count");
  const std::size_t digits = std::min(token.find_first_not_of("0123456789"), token.size());
  if (digits == 0) return;  // no count: the parser reports it
  if (digits > 18) throw InputError(file, "PTS declares more points than the limit of " + std::to_string(limits.max_vertices));
  const std::uint64_t points = std::stoull(token.substr(0, digits));
  check_count(file, "points", points, limits.max_vertices);
  if (u128(points) * 6 > file_bytes(path))  // a point takes at least "x y z\n"
    throw InputError(file, "truncated: PTS declares " + std::to_string(points) + " points, more than the file can hold");
}

std::uint64_t json_count(const nlohmann::json& j, const char* key, const std::string& file, const std::string& where) {
  if (!j.contains(key)) return 0;
  const nlohmann::json& v = j[key];
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0))
    throw InputError(file, where + " \"" + key + "\" is not a non-negative integer");
  return v.get<std::uint64_t>();
}

/// Bytes available to each glTF buffer: its embedded data, the GLB binary chunk, or the file it names.
std::uint64_t gltf_buffer_bytes(const nlohmann::json& buffer, std::size_t index, std::uint64_t bin_chunk,
                                const std::filesystem::path& path) {
  if (!buffer.contains("uri")) return index == 0 ? bin_chunk : 0;
  if (!buffer["uri"].is_string()) throw InputError(path.string(), "buffer " + std::to_string(index) + " uri is not a string");
  const std::string uri = buffer["uri"];
  if (uri.rfind("data:", 0) == 0) {
    const auto comma = uri.find(',');
    return comma == std::string::npos ? 0 : (uri.size() - comma - 1) / 4 * 3 + 3;
  }
  std::error_code ec;
  const auto n = std::filesystem::file_size(path.parent_path() / uri, ec);
  return ec ? ~0ull : n;  // a missing file is the parser's to report
}

void check_gltf_json(const std::string& text, std::uint64_t bin_chunk, const std::filesystem::path& path,
                     const DeclaredLimits& limits) {
  const std::string file = path.string();
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError(file, "invalid glTF JSON");
  auto array = [&](const char* key) -> const nlohmann::json& {
    static const nlohmann::json empty = nlohmann::json::array();
    if (!j.contains(key)) return empty;
    if (!j[key].is_array()) throw InputError(file, std::string("glTF \"") + key + "\" is not an array");
    return j[key];
  };
  std::vector<std::uint64_t> buffer_len;
  const nlohmann::json& buffers = array("buffers");
  for (std::size_t b = 0; b < buffers.size(); ++b) {
    const std::string where = "buffer " + std::to_string(b);
    if (!buffers[b].is_object()) throw InputError(file, where + " is not an object");
    const std::uint64_t len = json_count(buffers[b], "byteLength", file, where);
    if (len > gltf_buffer_bytes(buffers[b], b, bin_chunk, path))
      throw InputError(file, where + " declares " + std::to_string(len) + " bytes, more than its data holds");
    buffer_len.push_back(len);
  }
  std::vector<std::uint64_t> view_len, view_stride;
  const nlohmann::json& views = array("bufferViews");
  for (std::size_t v = 0; v < views.size(); ++v) {
    const std::string where = "bufferView " + std::to_string(v);
    if (!views[v].is_object()) throw InputError(file, where + " is not an object");
    const std::uint64_t buffer = json_count(views[v], "buffer", file, where);
    const std::uint64_t offset = json_count(views[v], "byteOffset", file, where);
    const std::uint64_t len = json_count(views[v], "byteLength", file, where);
    if (buffer >= buffer_len.size() || u128(offset) + len > buffer_len[buffer])
      throw InputError(file, where + " lies outside its buffer");
    view_len.push_back(len);
    view_stride.push_back(json_count(views[v], "byteStride", file, where));
  }
  static const std::map<std::uint64_t, std::uint64_t> component_bytes = {{5120, 1}, {5121, 1}, {5122, 2},
                                                                         {5123, 2}, {5125, 4}, {5126, 4}};
  static const std::map<std::string, std::uint64_t> components = {{"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4},
                                                                  {"MAT2", 4},   {"MAT3", 9}, {"MAT4", 16}};
  const std::uint64_t max_elements = std::uint64_t(std::min<u128>(std::max<u128>(limits.max_vertices, u128(3) * limits.max_faces), ~0ull));
  const nlohmann::json& accessors = array("accessors");
  for (std::size_t a = 0; a < accessors.size(); ++a) {
    const std::string where = "accessor " + std::to_string(a);
    const nlohmann::json& acc = accessors[a];
    if (!acc.is_object()) throw InputError(file, where + " is not an object");
    const std::uint64_t count = json_count(acc, "count", file, where);
    check_count(file, ("elements in " + where).c_str(), count, max_elements);
    const auto ct = component_bytes.find(json_count(acc, "componentType", file, where));
    const auto nc = acc.contains("type") && acc["type"].is_string() ? components.find(acc["type"].get<std::string>())
                                                                    : components.end();
    if (ct == component_bytes.end() || nc == components.end())
      throw InputError(file, where + " has an unknown component type or type");
    if (!acc.contains("bufferView") || count == 0) continue;
    const std::uint64_t view = json_count(acc, "bufferView", file, where);
    if (view >= view_len.size()) throw InputError(file, where + " names a missing bufferView");
    const std::uint64_t element = ct->second * nc->second;
    const std::uint64_t stride = view_stride[view] ? view_stride[view] : element;
    const u128 end = u128(json_count(acc, "byteOffset", file, where)) + u128(stride) * (count - 1) + element;
    if (end > view_len[view])
      throw InputError(file, where + " declares " + std::to_string(count) + " elements, more than its bufferView holds");
  }
}

void check_gltf(const std::filesystem::path& path, const DeclaredLimits& limits, bool binary) {
  const std::string file = path.string();
  if (!binary) {
    check_gltf_json(read_file_bytes(path), 0, path, limits);
    return;
  }
  std::ifstream in(path, std::ios::binary);
  const std::uint64_t size = file_bytes(path);
  std::array<std::uint32_t, 5> head{};  // magic, version, length, chunk 0 length, chunk 0 type
  in.read(reinterpret_cast<char*>(head.data()), sizeof head);
  if (in.gcount() < std::streamsize(sizeof head) || head[0] != 0x46546C67u) throw InputError(file, "not a GLB file (no glTF magic)");
  if (head[2] > size) throw InputError(file, "truncated: GLB header declares " + std::to_string(head[2]) + " bytes");
  if (head[4] != 0x4E4F534Au || u128(head[3]) + 20 > head[2]) throw InputError(file, "GLB JSON chunk is missing or truncated");
  std::string json(head[3], '\0');
  in.read(json.data(), std::streamsize(json.size()));
  std::uint64_t bin = 0;
  const std::uint64_t next = 20 + std::uint64_t(head[3]);
  if (next + 8 <= head[2]) {
    std::array<std::uint32_t, 2> chunk{};
    in.read(reinterpret_cast<char*>(chunk.data()), sizeof chunk);
    if (chunk[1] == 0x004E4942u) {
      if (next + 8 + u128(chunk[0]) > head[2]) throw InputError(file, "GLB binary chunk is truncated");
      bin = chunk[0];
    }
  }
  check_gltf_json(json, bin, path, limits);
}

}  // namespace

std::uint64_t PlyHeader::count(const std::string& name) const {
  for (const Element& e : elements)
    if (e.name == name) return e.count;
  return 0;
}

PlyHeader read_ply_header(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(file, "cannot open for reading");
  PlyHeader h;
  std::string line;
  bool magic = false, format = false;
  while (h.header_bytes < (1u << 16) && std::getline(in, line)) {
    h.header_bytes += line.size() + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (!magic) {
      if (key != "ply") throw InputError(file, "not a PLY file (no \"ply\" magic)");
      magic = true;
    } else if (key == "format") {
      std::string f;
      words >> f;
      if (f == "ascii") h.format = PlyHeader::Format::ascii;
      else if (f == "binary_little_endian") h.format = PlyHeader::Format::binary_little_endian;
      else if (f == "binary_big_endian") h.format = PlyHeader::Format::binary_big_endian;
      else throw InputError(file, "unknown PLY format \"" + f + "\"");
      format = true;
    } else if (key == "element") {
      PlyHeader::Element e;
      std::string count;
      if (!(words >> e.name >> count) || !parse_count(count, e.count))
        throw InputError(file, "malformed PLY element line \"" + line.substr(0, 80) + "\"");
      for (const PlyHeader::Element& other : h.elements)
        if (other.name == e.name) throw InputError(file, "PLY header declares the element \"" + e.name.substr(0, 40) + "\" twice");
      h.elements.push_back(e);
    } else if (key == "property") {
      if (h.elements.empty()) throw InputError(file, "PLY property before any element");
      std::string type;
      words >> type;
      const bool ascii = h.format == PlyHeader::Format::ascii;
      std::uint64_t bytes = 0;
      PlyHeader::Property prop;
      if (type == "list") {
        words >> prop.count_type >> prop.type;
        bytes = ply_scalar_bytes(prop.count_type);
        if (bytes == 0 || ply_scalar_bytes(prop.type) == 0) throw InputError(file, "unknown PLY list type in \"" + line.substr(0, 80) + "\"");
      } else {
        prop.type = type;
        bytes = ply_scalar_bytes(type);
        if (bytes == 0) throw InputError(file, "unknown PLY property type \"" + type.substr(0, 40) + "\"");
      }
      words >> prop.name;
      h.elements.back().properties.push_back(prop);
      h.elements.back().min_record_bytes += ascii ? 2 : bytes;  // ASCII: a digit and a separator
    } else if (key == "end_header") {
      if (!format) throw InputError(file, "PLY header lacks a format line");
      return h;
    } else if (key != "comment" && key != "obj_info" && !key.empty()) {
      throw InputError(file, "unknown PLY header line \"" + line.substr(0, 80) + "\"");
    }
  }
  throw InputError(file, "PLY header has no end_header in its first 64 KiB");
}

namespace {

/// The format a content-sniffing reader (assimp) sees.
std::string effective_extension(const std::filesystem::path& path) {
  std::string ext = lower_extension(path);
  if (ext != ".ply" && ext != ".stl" && ext != ".pcd" && ext != ".pts" && ext != ".gltf" && ext != ".glb") {
    char magic[4] = {};
    std::ifstream(path, std::ios::binary).read(magic, 4);
    if (std::memcmp(magic, "ply", 3) == 0 && (magic[3] == '\n' || magic[3] == '\r')) ext = ".ply";
    else if (std::memcmp(magic, "glTF", 4) == 0) ext = ".glb";
  }
  return ext;
}

}  // namespace

void check_declared_counts(const std::filesystem::path& path, const DeclaredLimits& limits) {
  const std::string ext = effective_extension(path);
  if (ext == ".ply") check_ply(path, limits);
  else if (ext == ".stl") check_stl(path, limits);
  else if (ext == ".pcd") check_pcd(path, limits);
  else if (ext == ".pts") check_pts(path, limits);
  else if (ext == ".gltf" || ext == ".glb") check_gltf(path, limits, ext == ".glb");
}

}  // namespace supple
