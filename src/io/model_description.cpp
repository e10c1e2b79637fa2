#include "io/model_description.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "io/file_access.h"

namespace supple {

namespace {

int bounded_int(const nlohmann::json& j, const char* key, int fallback, int lo, int hi, const std::string& name) {
  if (!j.contains(key)) return fallback;
  const nlohmann::json& v = j[key];
  if (!v.is_number_integer() || v.get<std::int64_t>() < lo || v.get<std::int64_t>() > hi)
    throw InputError(name, std::string("\"") + key + "\" must be an integer in [" + std::to_string(lo) + ", " +
                               std::to_string(hi) + "]");
  return v.get<int>();
}

}  // namespace

ModelDescription parse_model_description(const std::string& text, const std::string& name) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) throw InputError(name, "invalid JSON in the model description");
  if (!j.is_object() || !j.contains("widths")) throw InputError(name, "model description lacks \"widths\"");
  ModelDescription d;
  d.in_channels = bounded_int(j, "in_channels", d.in_channels, 1, kMaxModelChannels, name);
  d.out_channels = bounded_int(j, "out_channels", d.out_channels, 1, kMaxModelChannels, name);
  const nlohmann::json& w = j["widths"];
  if (!w.is_array() || w.size() != 6) throw InputError(name, "\"widths\" must list 6 layer widths");
  for (const nlohmann::json& e : w) {
    if (!e.is_number_integer() || e.get<std::int64_t>() < 1 || e.get<std::int64_t>() > kMaxModelWidth)
      throw InputError(name, "\"widths\" entries must be integers in [1, " + std::to_string(kMaxModelWidth) + "]");
    d.widths.push_back(e.get<int>());
  }
  if (j.contains("step")) {
    if (!j["step"].is_number_integer() || j["step"].get<std::int64_t>() < 0)
      throw InputError(name, "\"step\" must be a non-negative integer");
    d.step = j["step"].get<std::int64_t>();
  }
  for (const auto& [key, field] :
       {std::pair{"profile", &d.profile}, {"category", &d.category}, {"module", &d.module}, {"init", &d.init}}) {
    if (!j.contains(key)) continue;
    if (!j[key].is_string()) throw InputError(name, std::string("\"") + key + "\" must be a string");
    *field = j[key].get<std::string>();
  }
  if (j.contains("outputs")) {
    const nlohmann::json& o = j["outputs"];
    if (!o.is_array() || 3 * o.size() != std::size_t(d.out_channels))
      throw InputError(name, "\"outputs\" must name one map per 3 output channels");
    for (const nlohmann::json& e : o) {
      if (!e.is_string()) throw InputError(name, "\"outputs\" entries must be strings");
      d.outputs.push_back(e.get<std::string>());
    }
  }
  const auto number = [&](const char* key, double& field, bool positive) {
    if (!j.contains(key)) return;
    const nlohmann::json& v = j[key];
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 0 || (positive && v.get<double>() == 0))
      throw InputError(name, std::string("\"") + key + "\" must be a " + (positive ? "positive" : "non-negative") + " number");
    field = v.get<double>();
  };
  number("wall_seconds", d.wall_seconds, false);
  number("sigma", d.sigma, true);
  number("zoom_radius", d.zoom_radius, true);
  d.heatmap_size = bounded_int(j, "heatmap_size", 0, 1, kMaxModelImageSize, name);
  d.profile_size = bounded_int(j, "profile_size", 0, 1, kMaxModelImageSize, name);
  if (d.heatmap_size > 0 && d.profile_size > 0 && d.profile_size % d.heatmap_size != 0)
    throw InputError(name, "\"profile_size\" must be a multiple of \"heatmap_size\"");
  return d;
}

ModelDescription read_model_description(const std::filesystem::path& path) {
  return parse_model_description(read_file_bytes(path, "model description not found (train it with `supple train`)"),
                                 path.string());
}

}  // namespace supple
