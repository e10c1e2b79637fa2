#pragma once
// Left and right named by the character's own sides. The networks' left/right labels are a guess
// (training scores each shape against its mirrored labelling too, category_layout.h
// mirror_joints), so without this a skeleton comes out mirror-named about half the time. The
// skeleton and its surface tell its sides: up and forward give the character's left =
// up x forward (a right-handed frame, as OBJ, PLY and glTF use; any proper rotation and scale
// keep it):
//   body:      up pelvis -> spine3; forward where the feet point (ankle -> foot) plus where the
//              knees bend (the knee's offset from the hip-ankle midpoint), both legs summed.
//              When those two disagree (across up; as on chibi characters whose foot joints
//              come out under the ankles) and a surface is given, where the foot's surface lies
//              off the shin's joins them: the toes lie ahead, so the mean offset across
//              knee -> ankle of the points nearest the ankle or foot joint beyond the ankle, less
//              that of the points nearest the ankle before it, both legs summed.
//   quadruped: forward pelvis -> neck1; up from the paws' mean to the spine's mean
// Each limb pair (a left/right pair of joints whose parent is on the midline, with the chains
// below them) whose "left" lies on the character's right swaps positions and confidences with its
// partner, joint by joint down the chains; names, parents and the tree stay. A hand's layout
// has no left/right pairs: which hand it is comes from its palm (hand_handedness).
#include <optional>
#include <vector>

#include "core/skeleton.h"

namespace supple {

/// The character's left as a unit vector in the skeleton's frame, by the cues above for
/// `skeleton.category` "body" or "quadruped"; nullopt for other categories, when a cue joint is
/// missing, or when the cues are degenerate (up and forward parallel or zero). `surface`: points
/// on the shape's surface (mesh vertices or a cloud) in the skeleton's frame; empty: joints only.
std::optional<Vec3> anatomical_left(const Skeleton& skeleton, const std::vector<Vec3>& surface = {});

enum class Handedness { left, right };

/// Which hand a "hand" skeleton is (layout names wrist, thumb2, index1/4, middle1/4, ring1/4,
/// pinky1/4): the palm's normal n = (middle1 - wrist) x (index1 - pinky1) points out of the back of
/// a right hand and out of the palm of a left one; the thumb stands out to the palm side and the
/// fingers bend to it, so the offsets along n of thumb2 from the wrist and of each finger's tip
/// from its base sum to > 0 for a left hand and < 0 for a right one. nullopt for other
/// categories, when a joint is missing, or when the sum or the palm is degenerate.
std::optional<Handedness> hand_handedness(const Skeleton& skeleton);

/// "left" | "right".
const char* handedness_name(Handedness h);

/// Swaps mirror chains so each limb pair's left joint lies on the character's left, judged by the
/// limb's first two joints against its partner's (a body's arms may cross the midline further
/// down), for an animal by the whole chains (its legs do not; a lower leg parsed astray does not
/// turn the pair). Returns how many limb pairs were swapped; 0 and the skeleton unchanged when
/// anatomical_left (of `surface`, as there) has no answer.
int name_sides_anatomically(Skeleton& skeleton, const std::vector<Vec3>& surface = {});

}  // namespace supple
