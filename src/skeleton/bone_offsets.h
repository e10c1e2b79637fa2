#pragma once
// Joints the joint maps place steadily too far along (or short of) their bone. An animal's ear
// base comes out about 1.4 units (0.16 of its bone from the head) further up the ear than its
// label in 88 % of training-seed animals, against an IoU bound of about 3: its map's blob sits on
// the ear's root, where the ear's tube leaves the skull, while the label lies in the skull. Such
// an offset is a property of the trained weights, measured on shapes of the training seed with
// the offsets off (scripts/bone_offsets.py over `supple eval --no-bone-offsets --joints-csv`),
// and is remeasured when the model changes. Frame: any (the offsets are fractions of bones).
#include <string>
#include <vector>

#include "core/skeleton.h"

namespace supple {

/// One joint's offset: it moves by `fraction` times its bone (its parent -> it) along that bone
/// (negative: toward the parent).
struct BoneOffset {
  std::string joint;
  double fraction = 0;
};

/// The offsets extraction applies to a category's skeletons ("body", "hand", "quadruped"; none
/// for others), measured for the shipped joint models (models/README.md gives the command).
std::vector<BoneOffset> measured_bone_offsets(const std::string& category);

/// Moves each joint of `skeleton` named in `offsets` that has a parent by its fraction of its
/// bone, all from the positions before any moved (a joint's bone is the one it was extracted
/// with). Joints not found, roots and zero-length bones are left alone. Returns how many moved.
int offset_along_bones(Skeleton& skeleton, const std::vector<BoneOffset>& offsets);

}  // namespace supple
