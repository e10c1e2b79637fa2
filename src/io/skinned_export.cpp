#include "io/skinned_export.h"

#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_NO_INCLUDE_STB_IMAGE
#define TINYGLTF_NO_INCLUDE_STB_IMAGE_WRITE
#include <tiny_gltf.h>

#include <cstring>
#include <iomanip>
#include <set>
#include <sstream>

#include "core/errors.h"

namespace supple {

namespace {

struct Tree {
  int root = -1;
  std::vector<std::vector<int>> children;
};

/// The joint tree; checks the invariants the exports rely on (one root, unique names; the
/// reader and the assembly already exclude cycles).
Tree checked_tree(const Skeleton& s) {
  SUPPLE_CHECK(!s.joints.empty(), "export: the skeleton has no joints");
  Tree t;
  t.children.resize(s.joints.size());
  std::set<std::string> names;
  for (std::size_t j = 0; j < s.joints.size(); ++j) {
    SUPPLE_CHECK(names.insert(s.joints[j].name).second, "export: joint name '" + s.joints[j].name + "' repeats");
    const int p = s.joints[j].parent;
    if (p < 0) {
      SUPPLE_CHECK(t.root < 0, "export: the skeleton has more than one root");
      t.root = int(j);
      continue;
    }
    SUPPLE_CHECK(p < int(s.joints.size()) && p != int(j), "export: joint '" + s.joints[j].name + "' has a bad parent");
    t.children[p].push_back(int(j));
  }
  SUPPLE_CHECK(t.root >= 0, "export: the skeleton has no root");
  // every joint reachable from the root (no cycles)
  std::vector<int> stack = {t.root};
  std::size_t seen = 0;
  while (!stack.empty() && seen <= s.joints.size()) {
    const int j = stack.back();
    stack.pop_back();
    ++seen;
    for (int c : t.children[j]) stack.push_back(c);
  }
  SUPPLE_CHECK(seen == s.joints.size(), "export: the joints do not form one tree");
  return t;
}

template <typename T>
int add_view(tinygltf::Model& m, const std::vector<T>& data, int target) {
  std::vector<unsigned char>& buf = m.buffers[0].data;
  while (buf.size() % 4) buf.push_back(0);
  tinygltf::BufferView v;
  v.buffer = 0;
  v.byteOffset = buf.size();
  v.byteLength = data.size() * sizeof(T);
  v.target = target;
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  buf.insert(buf.end(), bytes, bytes + v.byteLength);
  m.bufferViews.push_back(v);
  return int(m.bufferViews.size()) - 1;
}

int add_accessor(tinygltf::Model& m, int view, int component, int type, std::size_t count) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.componentType = component;
  a.type = type;
  a.count = count;
  m.accessors.push_back(a);
  return int(m.accessors.size()) - 1;
}

}  // namespace

std::string encode_skinned_glb(const Mesh& mesh, const Skeleton& s, const SkinWeights& w) {
  const Tree tree = checked_tree(s);
  const std::size_t V = mesh.num_vertices();
  SUPPLE_CHECK(V > 0 && mesh.num_faces() > 0, "export: the mesh is empty");
  SUPPLE_CHECK(w.joints.size() == V && w.weights.size() == V, "export: skin weights do not match the mesh");
  SUPPLE_CHECK(s.joints.size() <= 65535, "export: too many joints for JOINTS_0");

  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "supple";
  m.buffers.resize(1);

  std::vector<float> pos(3 * V);
  std::vector<double> lo(3, 1e300), hi(3, -1e300);
  for (std::size_t v = 0; v < V; ++v)
    for (int a = 0; a < 3; ++a) {
      pos[3 * v + a] = float(mesh.vertices[v][a]);
      lo[a] = std::min(lo[a], double(pos[3 * v + a]));
      hi[a] = std::max(hi[a], double(pos[3 * v + a]));
    }
  std::vector<std::uint32_t> index;
  index.reserve(3 * mesh.num_faces());
  for (const Triangle& t : mesh.faces)
    for (int k : t) index.push_back(std::uint32_t(k));
  std::vector<std::uint16_t> joints(4 * V);
  std::vector<float> weights(4 * V);
  for (std::size_t v = 0; v < V; ++v) {
    // unused slots (weight 0) take joints the vertex does not use, so no index repeats
    std::uint16_t spare = 0;
    auto in_use = [&](int j) {
      for (int i = 0; i < 4; ++i)
        if (w.weights[v][i] > 0 && w.joints[v][i] == j) return true;
      return false;
    };
    for (int i = 0; i < 4; ++i) {
      if (w.weights[v][i] > 0) {
        SUPPLE_CHECK(w.joints[v][i] >= 0 && w.joints[v][i] < int(s.joints.size()), "export: skin weight names a joint out of range");
        joints[4 * v + i] = std::uint16_t(w.joints[v][i]);
        weights[4 * v + i] = w.weights[v][i];
        continue;
      }
      while (spare + 1 < int(s.joints.size()) && in_use(spare)) ++spare;
      joints[4 * v + i] = spare;
      if (spare + 1 < int(s.joints.size())) ++spare;
    }
  }

  const int a_pos = add_accessor(m, add_view(m, pos, TINYGLTF_TARGET_ARRAY_BUFFER), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, V);
  m.accessors[a_pos].minValues = lo;
  m.accessors[a_pos].maxValues = hi;
  const int a_idx = add_accessor(m, add_view(m, index, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                                 TINYGLTF_TYPE_SCALAR, index.size());
  const int a_jnt = add_accessor(m, add_view(m, joints, TINYGLTF_TARGET_ARRAY_BUFFER), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                 TINYGLTF_TYPE_VEC4, V);
  const int a_wgt = add_accessor(m, add_view(m, weights, TINYGLTF_TARGET_ARRAY_BUFFER), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, V);
  std::vector<float> ibm;
  for (const Joint& j : s.joints) {
    const float t[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, float(-j.pos.x()), float(-j.pos.y()), float(-j.pos.z()), 1};
    ibm.insert(ibm.end(), t, t + 16);
  }
  const int a_ibm = add_accessor(m, add_view(m, ibm, 0), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, s.joints.size());
  m.bufferViews[m.accessors[a_ibm].bufferView].target = 0;

  tinygltf::Primitive prim;
  prim.attributes = {{"POSITION", a_pos}, {"JOINTS_0", a_jnt}, {"WEIGHTS_0", a_wgt}};
  prim.indices = a_idx;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh gm;
  gm.name = "mesh";
  gm.primitives.push_back(prim);
  m.meshes.push_back(gm);

  tinygltf::Node mesh_node;
  mesh_node.name = "mesh";
  mesh_node.mesh = 0;
  mesh_node.skin = 0;
  m.nodes.push_back(mesh_node);
  tinygltf::Skin skin;
  skin.name = "skeleton";
  skin.inverseBindMatrices = a_ibm;
  skin.skeleton = 1 + tree.root;
  for (std::size_t j = 0; j < s.joints.size(); ++j) {
    tinygltf::Node n;
    n.name = s.joints[j].name;
    const int p = s.joints[j].parent;
    const Vec3 t = p < 0 ? s.joints[j].pos : Vec3(s.joints[j].pos - s.joints[p].pos);
    n.translation = {t.x(), t.y(), t.z()};
    for (int c : tree.children[j]) n.children.push_back(1 + c);
    m.nodes.push_back(n);
    skin.joints.push_back(1 + int(j));
  }
  m.skins.push_back(skin);
  tinygltf::Scene scene;
  scene.nodes = {0, 1 + tree.root};
  m.scenes.push_back(scene);
  m.defaultScene = 0;

  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  SUPPLE_CHECK(writer.WriteGltfSceneToStream(&m, out, false, true), "export: GLB encoding failed");
  return out.str();
}

std::string encode_bvh(const Skeleton& s) {
  const Tree tree = checked_tree(s);
  const auto& children = tree.children;
  std::ostringstream out;
  out << std::setprecision(9) << "HIERARCHY\n";
  // iterative depth-first walk: (joint, state) with state 0 = open, 1 = close
  std::vector<std::pair<int, int>> stack = {{tree.root, 0}};
  std::vector<int> depth(s.joints.size(), 0);
  while (!stack.empty()) {
    const auto [j, state] = stack.back();
    stack.pop_back();
    const std::string pad(2 * depth[j], ' ');
    const Joint& jt = s.joints[j];
    if (state == 1) {
      if (children[j].empty()) {
        const Vec3 tip = jt.parent >= 0 ? Vec3(0.25 * (jt.pos - s.joints[jt.parent].pos)) : Vec3(0, 0.1, 0);
        out << pad << "  End Site\n" << pad << "  {\n" << pad << "    OFFSET " << tip.x() << " " << tip.y() << " " << tip.z() << "\n"
            << pad << "  }\n";
      }
      out << pad << "}\n";
      continue;
    }
    const Vec3 off = jt.parent >= 0 ? Vec3(jt.pos - s.joints[jt.parent].pos) : jt.pos;
    out << pad << (jt.parent < 0 ? "ROOT " : "JOINT ") << jt.name << "\n" << pad << "{\n"
        << pad << "  OFFSET " << off.x() << " " << off.y() << " " << off.z() << "\n"
        << pad << (jt.parent < 0 ? "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                                 : "  CHANNELS 3 Zrotation Xrotation Yrotation\n");
    stack.push_back({j, 1});
    for (auto c = children[j].rbegin(); c != children[j].rend(); ++c) {
      depth[*c] = depth[j] + 1;
      stack.push_back({*c, 0});
    }
  }
  // one rest frame: the root where its offset puts it, every rotation zero
  const Vec3& r = s.joints[tree.root].pos;
  out << "MOTION\nFrames: 1\nFrame Time: 0.0333333\n" << r.x() << " " << r.y() << " " << r.z();
  for (std::size_t k = 3; k < 6 + 3 * (s.joints.size() - 1); ++k) out << " 0";
  out << "\n";
  return out.str();
}

std::string encode_rignet_rig(const Skeleton& s, const SkinWeights* w) {
  const Tree tree = checked_tree(s);
  std::ostringstream out;
  out << std::setprecision(9);
  for (const Joint& j : s.joints) out << "joints " << j.name << " " << j.pos.x() << " " << j.pos.y() << " " << j.pos.z() << "\n";
  out << "root " << s.joints[tree.root].name << "\n";
  if (w)
    for (std::size_t v = 0; v < w->joints.size(); ++v) {
      out << "skin " << v;
      for (int i = 0; i < 4; ++i)
        if (w->weights[v][i] > 0) out << " " << s.joints[w->joints[v][i]].name << " " << w->weights[v][i];
      out << "\n";
    }
  for (const Joint& j : s.joints)
    if (j.parent >= 0) out << "hier " << s.joints[j.parent].name << " " << j.name << "\n";
  return out.str();
}

}  // namespace supple
