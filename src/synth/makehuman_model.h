#pragma once
// The CC0 MakeHuman body model (../shared/makehuman/): base mesh "hm08" (body group only), macro
// morph targets (gender, age, muscle, weight, height, proportions), the default 163-bone rig
// with its skin weights, and linear blend skinning. Units: MakeHuman's decimetres; frame: +y up,
// +z front, +x the character's left; rest pose: MakeHuman's A-pose.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/affine.h"
#include "core/mesh.h"

namespace supple {

/// Macro shape parameters, each in [0, 1] (MakeHuman's slider values).
struct MacroShape {
  double gender = 0.5;       ///< 0 female, 1 male
  double age = 0.5;          ///< 0 baby (1 y), 0.1875 child (11 y), 0.5 young adult (25 y), 1 old (90 y)
  double muscle = 0.5;
  double weight = 0.5;
  double height = 0.5;
  double proportions = 0.5;  ///< 0 uncommon, 1 ideal
};

struct MakeHumanBone {
  std::string name;
  int parent = -1;            ///< index into bones (parents precede children)
  int head = -1, tail = -1;   ///< indices into joint groups
  std::array<int, 3> plane{}; ///< joint groups spanning the bone's rotation plane
};

class MakeHumanModel {
 public:
  /// Reads base.obj, targets/macrodetails, rigs/default.mhskel and rigs/default_weights.mhw.
  /// Throws InputError naming the file for anything missing or malformed.
  static MakeHumanModel load(const std::filesystem::path& dir);

  /// Rest-pose vertices (all of base.obj) for a macro shape.
  std::vector<Vec3> shape(const MacroShape& macro) const;

  /// Positions of every joint group (mean of its vertices) for the given vertices.
  std::vector<Vec3> joint_positions(const std::vector<Vec3>& vertices) const;

  /// Global bone transforms for per-bone rotations about their heads, given in the rest
  /// frame (rotations[b] = identity leaves bone b as its parent moves it). `stretch` (empty, or
  /// one factor per bone) lengthens each bone along its rest direction before it is rotated.
  std::vector<Affine> bone_transforms(const std::vector<Vec3>& joints, const std::vector<Mat3>& rotations,
                                      const std::vector<double>& stretch = {}) const;

  /// Linear blend skinning of the vertices by the bone transforms.
  std::vector<Vec3> skin(const std::vector<Vec3>& vertices, const std::vector<Affine>& transforms) const;

  const std::vector<MakeHumanBone>& bones() const { return bones_; }
  int bone(const std::string& name) const;  ///< throws InvalidArgument if absent
  /// Faces of the "body" group, triangulated, indexing all base vertices.
  const std::vector<Triangle>& body_faces() const { return body_faces_; }
  std::size_t num_vertices() const { return base_.size(); }
  /// The directory it was read from (its clothes/ lie below it).
  const std::filesystem::path& directory() const { return dir_; }
  /// Sum of the skin weights of the given bones at each vertex (weights normalised per vertex).
  std::vector<double> weight_of(const std::vector<int>& bones) const;

 private:
  struct Target {
    std::vector<int> index;
    std::vector<Vec3> offset;
  };
  struct Influence {
    int bone;
    double weight;
  };
  std::filesystem::path dir_;
  std::vector<Vec3> base_;
  std::vector<Triangle> body_faces_;
  std::map<std::string, Target> targets_;  // key: file stem, e.g. "universal-male-young-..."
  std::vector<std::vector<int>> joint_groups_;
  std::map<std::string, int> joint_index_;
  std::vector<MakeHumanBone> bones_;
  std::vector<std::vector<Influence>> influences_;  // per vertex
  void add_target(const std::string& key, double w, std::vector<Vec3>& v) const;
};

}  // namespace supple
