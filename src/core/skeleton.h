#pragma once
// A rooted joint tree. Positions are in the frame the producer documents.
#include <string>
#include <vector>

#include "core/mesh.h"

namespace supple {

struct Joint {
  std::string name;
  int parent = -1;        ///< index into Skeleton::joints, -1 for a root
  Vec3 pos = Vec3::Zero();
  bool weighted = true;   ///< carries skin weights (false: helper, IK target, end marker)
  double confidence = 1;  ///< 0..1 for predicted joints, 1 for ground truth
};

struct Skeleton {
  std::string category;   ///< "body", "hand", "quadruped" or empty
  std::vector<Joint> joints;

  /// Each joint's children (indices into `joints`, in index order); a parent out of range is
  /// no joint's parent.
  std::vector<std::vector<int>> children() const {
    const int n = int(joints.size());
    std::vector<std::vector<int>> out(n);
    for (int j = 0; j < n; ++j)
      if (joints[j].parent >= 0 && joints[j].parent < n) out[joints[j].parent].push_back(j);
    return out;
  }

  /// Index of the first joint named `name`; -1 when there is none.
  int find_joint(const std::string& name) const {
    for (std::size_t j = 0; j < joints.size(); ++j)
      if (joints[j].name == name) return int(j);
    return -1;
  }
};

}  // namespace supple
