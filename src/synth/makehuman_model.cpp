#include "synth/makehuman_model.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/errors.h"
#include "synth/obj_fan_triangles.h"

namespace supple {

namespace {

nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  if (!in) throw InputError(p.string(), "cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(p.string(), std::string("invalid JSON: ") + e.what());
  }
}

/// Piecewise-linear weights of value v over breakpoints (one weight per breakpoint).
std::vector<double> hat_weights(double v, const std::vector<double>& at) {
  std::vector<double> w(at.size(), 0.0);
  v = std::clamp(v, at.front(), at.back());
  for (std::size_t k = 0; k + 1 < at.size(); ++k)
    if (v <= at[k + 1]) {
      const double t = (v - at[k]) / (at[k + 1] - at[k]);
      w[k] = 1 - t;
      w[k + 1] = t;
      break;
    }
  return w;
}

}  // namespace

MakeHumanModel MakeHumanModel::load(const std::filesystem::path& dir) {
  MakeHumanModel m;
  m.dir_ = dir;
  const auto obj = dir / "base.obj";
  tinyobj::ObjReaderConfig cfg;
  cfg.triangulate = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(obj.string(), cfg)) throw InputError(obj.string(), "cannot read: " + reader.Error());
  const auto& attrib = reader.GetAttrib();
  for (std::size_t k = 0; k + 2 < attrib.vertices.size(); k += 3)
    m.base_.emplace_back(attrib.vertices[k], attrib.vertices[k + 1], attrib.vertices[k + 2]);
  for (const auto& shape : reader.GetShapes())
    if (shape.name == "body") append_fan_triangles(shape.mesh, m.base_.size(), obj.string(), m.body_faces_);
  if (m.body_faces_.empty()) throw InputError(obj.string(), "no \"body\" group");

  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir / "targets" / "macrodetails")) {
    if (entry.path().extension() != ".target") continue;
    std::ifstream in(entry.path());
    Target t;
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream ss(line);
      int i;
      Vec3 d;
      if (!(ss >> i >> d.x() >> d.y() >> d.z()) || i < 0 || std::size_t(i) >= m.base_.size() || !d.allFinite())
        throw InputError(entry.path().string(), "malformed target line: " + line);
      t.index.push_back(i);
      t.offset.push_back(d);
    }
    m.targets_[entry.path().stem().string()] = std::move(t);
  }

  const auto skel_path = dir / "rigs" / "default.mhskel";
  const nlohmann::json skel = read_json(skel_path);
  try {
    for (const auto& [name, verts] : skel.at("joints").items()) {
      std::vector<int> g = verts.get<std::vector<int>>();
      for (int v : g)
        if (v < 0 || std::size_t(v) >= m.base_.size()) throw InputError(skel_path.string(), "joint vertex out of range");
      m.joint_index_[name] = int(m.joint_groups_.size());
      m.joint_groups_.push_back(std::move(g));
    }
    // bones in parent-first order
    std::map<std::string, nlohmann::json> pending;
    for (const auto& [name, b] : skel.at("bones").items()) pending[name] = b;
    std::map<std::string, int> index;
    while (!pending.empty()) {
      bool progress = false;
      for (auto it = pending.begin(); it != pending.end();) {
        const nlohmann::json& b = it->second;
        const bool root = b.at("parent").is_null();
        if (!root && !index.count(b.at("parent").get<std::string>())) { ++it; continue; }
        MakeHumanBone bone;
        bone.name = it->first;
        bone.parent = root ? -1 : index.at(b.at("parent").get<std::string>());
        bone.head = m.joint_index_.at(b.at("head").get<std::string>());
        bone.tail = m.joint_index_.at(b.at("tail").get<std::string>());
        const auto plane = skel.at("planes").at(b.at("rotation_plane").get<std::string>());
        for (int k = 0; k < 3; ++k) bone.plane[k] = m.joint_index_.at(plane.at(k).get<std::string>());
        index[bone.name] = int(m.bones_.size());
        m.bones_.push_back(bone);
        it = pending.erase(it);
        progress = true;
      }
      if (!progress) throw InputError(skel_path.string(), "bone parents form a cycle or are missing");
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(skel_path.string(), std::string("unexpected structure: ") + e.what());
  } catch (const std::out_of_range& e) {
    throw InputError(skel_path.string(), "refers to an undefined joint or plane");
  }

  const auto wpath = dir / "rigs" / "default_weights.mhw";
  const nlohmann::json weights = read_json(wpath);
  m.influences_.resize(m.base_.size());
  try {
    for (const auto& [bone, list] : weights.at("weights").items()) {
      const int b = m.bone(bone);
      for (const auto& pair : list) {
        const int v = pair.at(0).get<int>();
        const double w = pair.at(1).get<double>();
        if (v < 0 || std::size_t(v) >= m.base_.size() || !(w >= 0)) throw InputError(wpath.string(), "bad weight entry");
        m.influences_[v].push_back({b, w});
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(wpath.string(), std::string("unexpected structure: ") + e.what());
  } catch (const InvalidArgument& e) {
    throw InputError(wpath.string(), e.what());
  }
  for (auto& inf : m.influences_) {
    double s = 0;
    for (const Influence& i : inf) s += i.weight;
    if (s > 0)
      for (Influence& i : inf) i.weight /= s;
  }
  return m;
}

int MakeHumanModel::bone(const std::string& name) const {
  for (std::size_t b = 0; b < bones_.size(); ++b)
    if (bones_[b].name == name) return int(b);
  throw InvalidArgument("no MakeHuman bone named '" + name + "'");
}

void MakeHumanModel::add_target(const std::string& key, double w, std::vector<Vec3>& v) const {
  if (w == 0) return;
  const auto it = targets_.find(key);
  if (it == targets_.end()) return;  // the base shape itself has no target file content
  for (std::size_t k = 0; k < it->second.index.size(); ++k) v[it->second.index[k]] += w * it->second.offset[k];
}

std::vector<Vec3> MakeHumanModel::shape(const MacroShape& s) const {
  std::vector<Vec3> v = base_;
  const char* genders[2] = {"female", "male"};
  const char* ages[4] = {"baby", "child", "young", "old"};
  const char* levels[3] = {"min", "average", "max"};
  const auto gw = hat_weights(s.gender, {0, 1});
  const auto aw = hat_weights(s.age, {0, 0.1875, 0.5, 1});
  const auto mw = hat_weights(s.muscle, {0, 0.5, 1});
  const auto ww = hat_weights(s.weight, {0, 0.5, 1});
  const auto hw = hat_weights(s.height, {0, 0.5, 1});
  const auto pw = hat_weights(s.proportions, {0, 1});
  for (int g = 0; g < 2; ++g)
    for (int a = 0; a < 4; ++a)
      for (int mu = 0; mu < 3; ++mu)
        for (int we = 0; we < 3; ++we) {
          const double w = gw[g] * aw[a] * mw[mu] * ww[we];
          if (w == 0) continue;
          const std::string stem = std::string(genders[g]) + "-" + ages[a] + "-" + levels[mu] + "muscle-" + levels[we] + "weight";
          add_target("universal-" + stem, w, v);
          // height and proportion targets exist for young and old adults; children use the young ones
          const std::string adult = std::string(genders[g]) + "-" + (a == 3 ? "old" : "young") + "-" + levels[mu] +
                                    "muscle-" + levels[we] + "weight";
          add_target(adult + "-minheight", w * hw[0], v);
          add_target(adult + "-maxheight", w * hw[2], v);
          add_target(adult + "-uncommonproportions", w * pw[0], v);
          add_target(adult + "-idealproportions", w * pw[1], v);
        }
  return v;
}

std::vector<Vec3> MakeHumanModel::joint_positions(const std::vector<Vec3>& vertices) const {
  std::vector<Vec3> out;
  out.reserve(joint_groups_.size());
  for (const auto& g : joint_groups_) {
    Vec3 s = Vec3::Zero();
    for (int v : g) s += vertices[v];
    out.push_back(s / double(std::max<std::size_t>(1, g.size())));
  }
  return out;
}

std::vector<Affine> MakeHumanModel::bone_transforms(const std::vector<Vec3>& joints, const std::vector<Mat3>& rot,
                                                    const std::vector<double>& stretch) const {
  SUPPLE_CHECK(rot.size() == bones_.size(), "bone_transforms: one rotation per bone");
  SUPPLE_CHECK(stretch.empty() || stretch.size() == bones_.size(), "bone_transforms: one stretch per bone");
  std::vector<Affine> g(bones_.size());
  for (std::size_t b = 0; b < bones_.size(); ++b) {
    const Vec3& h = joints[bones_[b].head];
    Mat3 M = rot[b];
    if (!stretch.empty() && stretch[b] != 1) {
      const Vec3 d = (joints[bones_[b].tail] - h).normalized();
      if (d.allFinite()) M = M * (Mat3::Identity() + (stretch[b] - 1) * d * d.transpose());
    }
    const Affine local = Affine::rotation_about(h, M);
    g[b] = bones_[b].parent < 0 ? local : g[bones_[b].parent] * local;
  }
  return g;
}

std::vector<Vec3> MakeHumanModel::skin(const std::vector<Vec3>& vertices, const std::vector<Affine>& tr) const {
  std::vector<Vec3> out(vertices.size());
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    if (influences_[v].empty()) {
      out[v] = vertices[v];
      continue;
    }
    Vec3 p = Vec3::Zero();
    for (const Influence& i : influences_[v]) p += i.weight * tr[i.bone](vertices[v]);
    out[v] = p;
  }
  return out;
}

std::vector<double> MakeHumanModel::weight_of(const std::vector<int>& bones) const {
  std::vector<double> w(base_.size(), 0.0);
  for (std::size_t v = 0; v < base_.size(); ++v)
    for (const Influence& i : influences_[v])
      if (std::find(bones.begin(), bones.end(), i.bone) != bones.end()) w[v] += i.weight;
  return w;
}

}  // namespace supple
