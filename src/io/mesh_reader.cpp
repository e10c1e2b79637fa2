#include "io/mesh_reader.h"

#include <open3d/geometry/TriangleMesh.h>
#include <open3d/io/TriangleMeshIO.h>
#include <open3d/utility/Logging.h>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/errors.h"
#include "io/file_access.h"
#include "io/declared_counts.h"
#include "io/obj_reader.h"

namespace supple {

namespace {

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return e;
}

class SceneReader {
 public:
  SceneReader(const aiScene& scene, const std::string& file, const MeshReadLimits& limits)
      : scene_(scene), file_(file), limits_(limits) {}

  MeshAsset read() {
    visit(scene_.mRootNode, Eigen::Matrix4d::Identity(), -1);
    if (asset_.mesh.faces.empty()) throw InputError(file_, "no triangle faces (the file holds no surface)");
    if (!bones_.empty()) asset_.skin = build_skeleton();
    return std::move(asset_);
  }

 private:
  void visit(const aiNode* node, const Eigen::Matrix4d& parent, int depth) {
    if (depth > 4096) throw InputError(file_, "scene graph nested deeper than 4096 levels");
    const Eigen::Matrix4d global = parent * to_eigen(node->mTransformation);
    node_order_.push_back(node);
    for (unsigned k = 0; k < node->mNumMeshes; ++k) {
      if (node->mMeshes[k] >= scene_.mNumMeshes) throw InputError(file_, "node refers to a missing mesh");
      add_mesh(*scene_.mMeshes[node->mMeshes[k]], global);
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) visit(node->mChildren[c], global, depth + 1);
  }

  void add_mesh(const aiMesh& m, const Eigen::Matrix4d& global) {
    Mesh& out = asset_.mesh;
    const bool skinned = m.mNumBones > 0;
    const Eigen::Matrix4d T = skinned ? Eigen::Matrix4d::Identity() : global;
    if (out.vertices.size() + m.mNumVertices > limits_.max_vertices)
      throw InputError(file_, "more than " + std::to_string(limits_.max_vertices) + " vertices");
    const int offset = int(out.vertices.size());
    for (unsigned v = 0; v < m.mNumVertices; ++v) {
      const aiVector3D& p = m.mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw InputError(file_, "vertex " + std::to_string(v) + " has a non-finite coordinate");
      const Eigen::Vector4d q = T * Eigen::Vector4d(p.x, p.y, p.z, 1.0);
      out.vertices.emplace_back(q.x(), q.y(), q.z());
    }
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const aiFace& face = m.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      Triangle t;
      for (int k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= m.mNumVertices)
          throw InputError(file_, "face " + std::to_string(f) + " refers to vertex " + std::to_string(face.mIndices[k]) +
                                      " of " + std::to_string(m.mNumVertices));
        t[k] = offset + int(face.mIndices[k]);
      }
      out.faces.push_back(t);
      if (out.faces.size() > limits_.max_faces)
        throw InputError(file_, "more than " + std::to_string(limits_.max_faces) + " faces");
    }
    for (unsigned b = 0; b < m.mNumBones; ++b) {
      const aiBone& bone = *m.mBones[b];
      const Eigen::Matrix4d bind = to_eigen(bone.mOffsetMatrix).inverse();
      const Vec3 pos = bind.block<3, 1>(0, 3);
      if (!pos.allFinite()) throw InputError(file_, "bone '" + std::string(bone.mName.C_Str()) + "' has a singular bind matrix");
      bones_.emplace(bone.mName.C_Str(), pos);
    }
  }

  Skeleton build_skeleton() const {
    Skeleton s;
    std::map<std::string, int> index;
    for (const aiNode* n : node_order_) {
      const std::string name = n->mName.C_Str();
      if (!bones_.count(name) || index.count(name)) continue;
      int parent = -1;
      for (const aiNode* p = n->mParent; p; p = p->mParent) {
        auto it = index.find(p->mName.C_Str());
        if (it != index.end()) { parent = it->second; break; }
      }
      index[name] = int(s.joints.size());
      Joint j;
      j.name = name;
      j.parent = parent;
      j.pos = bones_.at(name);
      s.joints.push_back(j);
    }
    return s;
  }

  const aiScene& scene_;
  std::string file_;
  MeshReadLimits limits_;
  MeshAsset asset_;
  std::vector<const aiNode*> node_order_;
  std::map<std::string, Vec3> bones_;
};

/// assimp's OFF importer clamps out-of-range face indices to the last vertex; this checks them
/// first so that such a file is rejected instead of silently corrupted (ASCII OFF only).
void check_off_indices(const std::filesystem::path& path, const std::string& file, std::uintmax_t size,
                       const MeshReadLimits& limits) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> tokens;  // header tokens until the counts are known
  auto next_line = [&](std::string& out) {
    while (std::getline(in, out)) {
      const auto hash = out.find('#');
      if (hash != std::string::npos) out.resize(hash);
      if (out.find_first_not_of(" \t\r") != std::string::npos) return true;
    }
    return false;
  };
  if (!next_line(line)) return;
  std::istringstream head(line);
  std::string magic;
  head >> magic;
  // OFF, COFF, NOFF, CNOFF, STOFF, 4OFF...: anything else (assimp reads "OFF44 ..." as counts
  // run together with the keyword, and allocates for them) is not an OFF header
  if (magic.size() < 3 || magic.compare(magic.size() - 3, 3, "OFF") != 0)
    throw InputError(file, "not an OFF file: the first word is not OFF");
  if (line.find("BINARY") != std::string::npos) return;
  long nv = -1, nf = -1;
  if (!(head >> nv >> nf)) {
    if (!next_line(line)) return;
    std::istringstream counts(line);
    if (!(counts >> nv >> nf)) throw InputError(file, "OFF header lacks vertex and face counts");
  }
  if (nv < 0 || nf < 0) throw InputError(file, "OFF header has negative counts");
  if (std::uintmax_t(nv) > limits.max_vertices || std::uintmax_t(nf) > limits.max_faces)
    throw InputError(file, "OFF header declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                               " faces, over the limits of " + std::to_string(limits.max_vertices) + " and " +
                               std::to_string(limits.max_faces));
  if (std::uintmax_t(nv) + std::uintmax_t(nf) > size / 2)
    throw InputError(file, "truncated: OFF header declares " + std::to_string(nv) + " vertices and " +
                               std::to_string(nf) + " faces, more than the file can hold");
  for (long v = 0; v < nv; ++v)
    if (!next_line(line)) throw InputError(file, "truncated: expected " + std::to_string(nv) + " vertices");
  for (long f = 0; f < nf; ++f) {
    if (!next_line(line)) throw InputError(file, "truncated: expected " + std::to_string(nf) + " faces");
    std::istringstream face(line);
    long n = 0;
    face >> n;
    for (long k = 0; k < n; ++k) {
      long idx = -1;
      if (!(face >> idx)) throw InputError(file, "face " + std::to_string(f) + " is incomplete");
      if (idx < 0 || idx >= nv)
        throw InputError(file, "face " + std::to_string(f) + " refers to vertex " + std::to_string(idx) + " of " +
                                   std::to_string(nv));
    }
  }
}

/// A PLY mesh read by Open3D, checked like assimp's results; nothing when Open3D cannot read it
/// or finds no triangles.
std::optional<Mesh> read_ply_with_open3d(const std::filesystem::path& path, const std::string& file, const MeshReadLimits& limits) {
  open3d::utility::SetVerbosityLevel(open3d::utility::VerbosityLevel::Error);
  open3d::geometry::TriangleMesh tm;
  open3d::io::ReadTriangleMeshOptions options;
  if (!open3d::io::ReadTriangleMesh(path.string(), tm, options) || tm.triangles_.empty()) return std::nullopt;
  if (tm.vertices_.size() > limits.max_vertices) throw InputError(file, "more vertices than the limit of " + std::to_string(limits.max_vertices));
  if (tm.triangles_.size() > limits.max_faces) throw InputError(file, "more faces than the limit of " + std::to_string(limits.max_faces));
  Mesh m;
  m.vertices.reserve(tm.vertices_.size());
  for (const Eigen::Vector3d& v : tm.vertices_) {
    if (!v.allFinite()) throw InputError(file, "non-finite vertex coordinate");
    m.vertices.push_back(v);
  }
  for (const Eigen::Vector3i& t : tm.triangles_) {
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || std::size_t(t[k]) >= m.vertices.size()) throw InputError(file, "face index out of range");
    m.faces.push_back({t[0], t[1], t[2]});
  }
  return m;
}

}  // namespace

MeshAsset read_mesh_asset(const std::filesystem::path& path, const MeshReadLimits& limits) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(file, "no such file");
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(file, "not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(file, "cannot read: " + ec.message());
  if (size == 0) throw InputError(file, "empty file");
  if (size > limits.max_file_bytes)
    throw InputError(file, "file is larger than the limit of " + std::to_string(limits.max_file_bytes) + " bytes");
  if (!std::ifstream(path, std::ios::binary)) throw InputError(file, "cannot open for reading");

  const std::string ext = lower_extension(path);
  if (ext == ".off") check_off_indices(path, file, size, limits);
  check_declared_counts(path, {limits.max_vertices, limits.max_faces, /*surface=*/true});

  if (ext == ".obj") return MeshAsset{read_obj_mesh(path, limits), std::nullopt};

  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      file, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_ValidateDataStructure);
  if (!scene || !scene->mRootNode) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "unknown error";
    // assimp's binary PLY reader misreads some valid files (tests/data/
    // valid_binary_ply_assimp_misreads.ply); Open3D's (rply) gets a second say
    if (ext == ".ply")
      if (auto mesh = read_ply_with_open3d(path, file, limits)) return MeshAsset{std::move(*mesh), std::nullopt};
    throw InputError(file, "cannot parse mesh: " + why);
  }
  return SceneReader(*scene, file, limits).read();
}

Mesh read_mesh(const std::filesystem::path& path, const MeshReadLimits& limits) {
  return read_mesh_asset(path, limits).mesh;
}

}  // namespace supple
