#include "io/skeleton_json.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/errors.h"
#include "io/file_access.h"

namespace supple {

Skeleton parse_skeleton_json(const std::string& text, const std::string& name) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(name, std::string("invalid JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("joints") || !j["joints"].is_array())
    throw InputError(name, "expected an object with a \"joints\" array");
  Skeleton s;
  if (j.contains("category") && j["category"].is_string()) s.category = j["category"];
  const auto& joints = j["joints"];
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const auto& e = joints[k];
    const std::string where = "joint " + std::to_string(k);
    if (!e.is_object() || !e.contains("pos") || !e["pos"].is_array() || e["pos"].size() != 3)
      throw InputError(name, where + ": expected \"pos\" as [x, y, z]");
    Joint jt;
    for (int c = 0; c < 3; ++c) {
      if (!e["pos"][c].is_number()) throw InputError(name, where + ": position is not a number");
      jt.pos[c] = e["pos"][c].get<double>();
    }
    if (!jt.pos.allFinite()) throw InputError(name, where + ": non-finite position");
    if (e.contains("name")) {
      if (!e["name"].is_string()) throw InputError(name, where + ": name is not a string");
      jt.name = e["name"];
    }
    if (e.contains("parent")) {
      if (!e["parent"].is_number_integer()) throw InputError(name, where + ": parent is not an integer");
      jt.parent = e["parent"].get<int>();
    }
    if (e.contains("weighted") && e["weighted"].is_boolean()) jt.weighted = e["weighted"];
    if (e.contains("confidence") && e["confidence"].is_number()) jt.confidence = e["confidence"];
    s.joints.push_back(jt);
  }
  const int n = int(s.joints.size());
  for (int k = 0; k < n; ++k) {
    const int p = s.joints[k].parent;
    if (p < -1 || p >= n || p == k) throw InputError(name, "joint " + std::to_string(k) + ": parent out of range");
    int steps = 0;  // iterative walk to the root: a cycle is detected without recursion
    for (int a = p; a != -1; a = s.joints[a].parent)
      if (++steps > n) throw InputError(name, "joint " + std::to_string(k) + ": parents form a cycle");
  }
  return s;
}

Skeleton read_skeleton_json(const std::filesystem::path& path) {
  return parse_skeleton_json(read_file_bytes(path, "cannot open skeleton file"), path.string());
}

std::string encode_skeleton_json(const Skeleton& s) {
  nlohmann::json j;
  j["category"] = s.category;
  j["joints"] = nlohmann::json::array();
  for (const Joint& jt : s.joints)
    j["joints"].push_back({{"name", jt.name}, {"parent", jt.parent}, {"pos", {jt.pos.x(), jt.pos.y(), jt.pos.z()}},
                           {"weighted", jt.weighted}});
  return j.dump(2) + "\n";
}

}  // namespace supple
