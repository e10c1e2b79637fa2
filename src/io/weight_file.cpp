#include "io/weight_file.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "io/atomic_output.h"
#include "io/file_access.h"

namespace supple {

namespace {

static_assert(sizeof(float) == 4, "weights are stored as 32-bit floats");

void put_u64_le(std::string& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(char((v >> (8 * i)) & 0xff));
}

std::uint64_t get_u64_le(const std::string& in) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | std::uint8_t(in[std::size_t(i)]);
  return v;
}

bool little_endian() {
  const std::uint32_t one = 1;
  std::uint8_t first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

/// Elements of `shape`, or -1 when a size is negative or the product passes `limit`.
std::int64_t element_count(const std::vector<std::int64_t>& shape, std::uint64_t limit) {
  std::uint64_t n = 1;
  for (std::int64_t d : shape) {
    if (d < 0) return -1;
    if (d != 0 && n > limit / std::uint64_t(d)) return -1;
    n *= std::uint64_t(d);
  }
  return std::int64_t(n);
}

}  // namespace

std::string encode_weight_file(const std::vector<NamedArray>& arrays) {
  SUPPLE_CHECK(little_endian(), "weight files are written on little-endian machines only");
  std::vector<const NamedArray*> sorted;
  for (const NamedArray& a : arrays) sorted.push_back(&a);
  std::sort(sorted.begin(), sorted.end(), [](const NamedArray* a, const NamedArray* b) { return a->name < b->name; });
  nlohmann::json header = nlohmann::json::object();
  std::uint64_t offset = 0;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const NamedArray& a = *sorted[i];
    SUPPLE_CHECK(!a.name.empty() && a.name != "__metadata__", "weight file: a tensor needs a name");
    SUPPLE_CHECK(i == 0 || sorted[i - 1]->name != a.name, "weight file: duplicate tensor " + a.name);
    SUPPLE_CHECK(element_count(a.shape, ~std::uint64_t(0) / 4) == std::int64_t(a.values.size()),
                 "weight file: tensor " + a.name + " does not fill its shape");
    const std::uint64_t end = offset + 4 * std::uint64_t(a.values.size());
    header[a.name] = {{"dtype", "F32"}, {"shape", a.shape}, {"data_offsets", {offset, end}}};
    offset = end;
  }
  std::string text = header.dump();
  text.append((8 - text.size() % 8) % 8, ' ');  // the data starts 8-byte aligned
  std::string out;
  out.reserve(8 + text.size() + offset);
  put_u64_le(out, text.size());
  out += text;
  for (const NamedArray* a : sorted)
    out.append(reinterpret_cast<const char*>(a->values.data()), a->values.size() * sizeof(float));
  return out;
}

std::vector<NamedArray> decode_weight_file(const std::string& bytes, const std::string& name) {
  if (!little_endian()) throw InputError(name, "weight files are read on little-endian machines only");
  if (bytes.size() < 8) throw InputError(name, "not a weight file (shorter than its 8-byte header length)");
  const std::uint64_t header_bytes = get_u64_le(bytes);
  if (header_bytes > kMaxWeightHeaderBytes || header_bytes > bytes.size() - 8)
    throw InputError(name, "weight file header length " + std::to_string(header_bytes) + " exceeds the file or the limit");
  const nlohmann::json header = nlohmann::json::parse(bytes.begin() + 8, bytes.begin() + 8 + std::ptrdiff_t(header_bytes), nullptr, false);
  if (header.is_discarded() || !header.is_object()) throw InputError(name, "weight file header is not a JSON object");
  if (header.size() > kMaxWeightTensors + 1) throw InputError(name, "weight file lists too many tensors");
  const std::uint64_t data_bytes = bytes.size() - 8 - header_bytes;
  const char* data = bytes.data() + 8 + header_bytes;
  std::vector<NamedArray> arrays;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> ranges;
  for (const auto& [key, entry] : header.items()) {
    if (key == "__metadata__") continue;
    const std::string what = "weight file tensor \"" + key.substr(0, 80) + "\": ";
    if (!entry.is_object() || !entry.contains("dtype") || !entry.contains("shape") || !entry.contains("data_offsets"))
      throw InputError(name, what + "needs dtype, shape and data_offsets");
    if (entry["dtype"] != "F32") throw InputError(name, what + "dtype must be \"F32\"");
    const nlohmann::json& shape = entry["shape"];
    const nlohmann::json& range = entry["data_offsets"];
    if (!shape.is_array() || shape.size() > std::size_t(kMaxWeightRank))
      throw InputError(name, what + "shape must list at most " + std::to_string(kMaxWeightRank) + " sizes");
    NamedArray a;
    a.name = key;
    for (const nlohmann::json& d : shape) {
      if (!d.is_number_unsigned()) throw InputError(name, what + "shape sizes must be non-negative integers");
      a.shape.push_back(std::int64_t(std::min<std::uint64_t>(d.get<std::uint64_t>(), std::uint64_t(INT64_MAX))));
    }
    if (!range.is_array() || range.size() != 2 || !range[0].is_number_unsigned() || !range[1].is_number_unsigned())
      throw InputError(name, what + "data_offsets must be two non-negative integers");
    const std::uint64_t begin = range[0].get<std::uint64_t>(), end = range[1].get<std::uint64_t>();
    const std::int64_t n = element_count(a.shape, data_bytes / 4);
    if (begin > end || end > data_bytes) throw InputError(name, what + "data_offsets lie outside the data");
    if (n < 0 || end - begin != 4 * std::uint64_t(n)) throw InputError(name, what + "data_offsets do not match its shape");
    a.values.resize(std::size_t(n));
    if (n > 0) std::memcpy(a.values.data(), data + begin, std::size_t(end - begin));
    for (float v : a.values)
      if (!std::isfinite(v)) throw InputError(name, what + "holds a value that is not finite");
    ranges.push_back({begin, end});
    arrays.push_back(std::move(a));
  }
  std::sort(ranges.begin(), ranges.end());
  std::uint64_t covered = 0;
  for (const auto& [begin, end] : ranges) {
    if (begin != covered) throw InputError(name, "weight file tensors overlap or leave gaps in the data");
    covered = end;
  }
  if (covered != data_bytes) throw InputError(name, "weight file data has bytes no tensor covers");
  std::sort(arrays.begin(), arrays.end(), [](const NamedArray& a, const NamedArray& b) { return a.name < b.name; });
  return arrays;
}

std::vector<NamedArray> read_weight_file(const std::filesystem::path& path) {
  return decode_weight_file(read_file_bytes(path, "model file not found (train it with `supple train`)"), path.string());
}

void write_weight_file(const std::filesystem::path& path, const std::vector<NamedArray>& arrays) {
  write_file_atomic(path, encode_weight_file(arrays));
}

}  // namespace supple
