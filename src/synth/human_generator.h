#pragma once
// Bodies and hands from the MakeHuman model: a random macro shape (child to old, slim to heavy,
// female to male, short to tall; for some bodies the large head and short limbs of stylised
// game characters), a random pose within joint limits (everyday, wide, sitting, arms against the
// torso, crossed legs, the T- to A-pose of rigged assets; for hands open, curled, fists and
// pinches, optionally splayed wide), posed by linear blend skinning; optionally chibi
// proportions (some blocky: a box head on a short neck; some long-limbed: the big head on slim
// limbs of near-ordinary length), clothes and hair.
// Bodies carry the SMPL 24-joint skeleton, hands (the left hand cut at the wrist or a little up
// the forearm, mirrored to a right hand half of the time) the 25-joint OpenXR hand skeleton
// less its palm, both read off the posed MakeHuman rig.
// Deterministic by seed.
#include <cstdint>

#include "core/random.h"

#include "synth/generated_shape.h"
#include "synth/hair_volumes.h"
#include "synth/makehuman_clothes.h"
#include "synth/makehuman_model.h"

namespace supple {

struct HumanGeneratorOptions {
  double pose_strength = 1.0;  ///< scales every joint range (0: rest A-pose)
  double bone_jitter = 0.08;   ///< limb and finger bones are lengthened by up to +-this fraction, each side on its own
  double stylised_share = 0.3;      ///< fraction of stylised bodies: larger head, shorter limbs
  double max_head_scale = 3.0;      ///< their head scale, uniform in [1.1, this]
  double min_limb_scale = 0.6;      ///< their arms' and legs' lengths, each uniform in [this, 1]
  /// Fraction of chibi bodies (drawn apart from the rest, so the other bodies do not change):
  /// bind pose, head 2.5-4.5 times, arms and legs 0.4-0.7 times as long and 1.2-1.8 times as
  /// thick. 0 by default: the generated test sets hold none.
  double chibi_share = 0;
  /// Fraction of the chibi bodies drawn blocky (drawn apart from the rest; 0 by default): the
  /// box head of low-poly game characters sitting on the shoulders: the head squared toward
  /// its bounding box by kBlockyHeadMin-1 (1: a box), the neck kBlockyNeckMin-Max times as long.
  double blocky_share = 0;
  /// Fraction of the chibi bodies drawn long-limbed (drawn apart from the rest; 0 by default):
  /// the big head on slim limbs of near-ordinary length, as many game characters are drawn:
  /// arms and legs kLongLimbMin-1 times as long and kLongLimbThickMin-Max times as thick, in
  /// place of the chibi's short thick limbs.
  double long_limbed_share = 0;
  /// Fraction of bodies drawn mirror-symmetric in the bind pose of rigged assets, as game
  /// characters and scanned templates are delivered (drawn apart from the rest; 0 by default):
  /// the left side's joint angles and bone lengths drawn, the right side's their mirror image
  /// through the body's midplane (x = 0 of the base mesh).
  double symmetric_share = 0;
  /// Fraction of bodies whose arms hang against the trunk (drawn apart like the clothes; 0 by
  /// default), in any pose, chibi and symmetric bodies included: each upper arm lowered to
  /// kArmsDownAbduction degrees from the trunk and swung kArmsDownSwing degrees forward or back,
  /// its elbow anywhere from straight to folded across the chest (kArmsDownElbow). Everyday poses
  /// seldom lower an arm that far; scans and characters often do.
  double arms_down_share = 0;
  /// Fraction of clothed bodies (drawn apart from the rest, so the other bodies do not change;
  /// 0 by default): a MakeHuman suit (85 %), shoes (70 %) and a hat (25 %), each fitted to the
  /// posed body, the body surface each hides removed (synth/makehuman_clothes.h).
  double clothed_share = 0;
  /// Fraction of bodies with hair (drawn apart like the clothes; 0 by default): overlapping
  /// shells over the head, some with long hair, a ponytail or buns (synth/hair_volumes.h).
  double hair_share = 0;
  /// Fraction of hands drawn open with the fingers splayed wide (drawn apart like the clothes;
  /// 0 by default): 8-15 degrees per finger away from the middle one at the knuckles (the thumb
  /// twice that), where other open hands fan 0-7 degrees: the "five" of hand-tracking rigs.
  double splayed_share = 0;
  /// Fraction of hands whose fingers' length against the palm goes beyond MakeHuman's: each
  /// finger's proximal bone, and with it the bones it carries, stretched by one factor for the
  /// hand, uniform in [kVariedFingerMin, kVariedFingerMax], times its own in [0.95, 1.05]
  /// (drawn apart like the clothes; 0 by default).
  double varied_share = 0;
};

/// Length of a finger's proximal phalanx over its middle one in generated hands (index to little
/// finger; anatomy gives 1.6-1.8). MakeHuman's rig starts each finger at the web between the
/// fingers, where the skin folds (1.1-1.5 there); the generator moves that joint, the knuckle,
/// back along the proximal bone to this length before posing, so fingers bend about it and
/// its label sits where anatomy and hand-tracking skeletons put the knuckle.
constexpr double kProximalToMiddlePhalanx = 1.7;

/// The ranges of a blocky chibi body's head squaring and neck length (blocky_share; neck:
/// factors of its length, neck joint to head joint).
constexpr double kBlockyHeadMin = 0.5;
constexpr double kBlockyNeckMin = 0.1, kBlockyNeckMax = 0.5;

/// The ranges of a long-limbed chibi body's limbs (long_limbed_share): length factor (the upper
/// bone's stretch, carried down the limb) and thickness factor about the bones.
constexpr double kLongLimbMin = 0.7;
constexpr double kLongLimbThickMin = 0.8, kLongLimbThickMax = 1.2;
/// The ranges of arms_down_share's arms, in degrees about the rest frame (the left arm's signs):
/// the upper arm's abduction (about z: 0 is MakeHuman's A-pose, -40 straight down, -22 about 20
/// degrees out from the trunk, -48 a little across it), its swing (about x: negative forward)
/// and twist (about y); the elbow's bend about its hinge (negative straightens MakeHuman's rest
/// elbow, itself about 45 degrees bent at its labels; 100 brings the forearm across the chest).
constexpr double kArmsDownAbduction[2] = {-48, -22};
constexpr double kArmsDownSwing[2] = {-35, 15};
constexpr double kArmsDownTwist = 20;
constexpr double kArmsDownElbow[2] = {-40, 100};

/// The range of a varied hand's finger factor (HumanGeneratorOptions::varied_share).
constexpr double kVariedFingerMin = 0.9, kVariedFingerMax = 1.3;

/// Fingertip labels (thumb4 to pinky4) lie this many finger radii inside the skin: OpenXR's tip
/// joint is the centre of the fingertip, one radius (its distance to the skin) from the end.
/// MakeHuman's distal bones end on the skin, where a label's distance to the surface, the IoU
/// threshold of DESIGN 10, is 0 to 0.3 % of the hand's bounding radius. The radius is the distal
/// joint's distance to the skin; the label moves back along the distal bone from its tail by it,
/// at most half the bone's length.
constexpr double kFingertipInset = 1.0;

/// Width of the row of the index to little fingers' metacarpal bases (the carpometacarpal joints,
/// labels index0-pinky0) over the width of their knuckles' row: the carpal bones they sit on
/// span about half the palm's width at the knuckles. MakeHuman's rig starts the index and middle
/// metacarpals at one point and the ring and little ones at another; the generator spreads the
/// four bases about those two points' mean as a copy of the knuckles' row scaled by this.
constexpr double kMetacarpalBaseSpread = 0.5;

class HumanGenerator {
 public:
  explicit HumanGenerator(const MakeHumanModel& model, HumanGeneratorOptions options = {});

  GeneratedShape body(std::uint64_t seed) const;
  GeneratedShape hand(std::uint64_t seed) const;

 private:
  struct JointLimit {
    int bone;
    double x[2], y[2], z[2];  // degrees about the rest-frame axes
  };
  std::vector<double> bone_stretch(Random& rng, const std::vector<std::string>& prefixes) const;
  /// Lowers both arms against the trunk (arms_down_share): rot's upper arms and elbows
  /// replaced by draws from rng within the kArmsDown ranges, the elbow bent about an anatomical
  /// hinge (across the posed upper arm and the chest's forward direction).
  void hang_arms(std::vector<Mat3>& rot, const std::vector<Vec3>& joints, Random& rng) const;
  /// The rotation a bone's rest-frame rotations give it in the world: rot of it and every bone
  /// above it, composed.
  Mat3 world_rotation(const std::vector<Mat3>& rot, int bone) const;
  /// Sets each right-side bone's rotation (rest-frame, as bone_transforms takes it) and stretch
  /// to the mirror image of its left partner's (symmetric_share).
  void mirror_right_side(std::vector<Mat3>& rot, std::vector<double>& stretch) const;
  /// Moves the index to little fingers' knuckles (rest joint positions, MakeHuman units) back
  /// along their proximal bones to kProximalToMiddlePhalanx.
  void anatomical_knuckles(std::vector<Vec3>& joints) const;
  /// The rest positions (MakeHuman units) of the index to little fingers' metacarpal bases, in
  /// that order, from the rest joints with the knuckles already moved (kMetacarpalBaseSpread).
  std::vector<Vec3> metacarpal_bases(const std::vector<Vec3>& joints) const;
  const MakeHumanModel& model_;
  HumanGeneratorOptions options_;
  std::vector<JointLimit> body_limits_;
  std::vector<int> smpl_bones_;   // bone whose head is each SMPL joint (-1: special)
  struct HangingArm {
    bool left;
    int upper, fore, chest;  // upperarm01, lowerarm01 and the clavicle's parent
  };
  std::vector<HangingArm> hanging_arms_;
  int head_bone_ = -1;            // the head's bone (its head: the neck's top; its tail: the crown)
  std::vector<std::pair<int, int>> right_of_left_;  // (left bone, its right partner) for every ".R" bone
  std::vector<int> hand_bones_;   // bones of the left hand: wrist, metacarpals 1-4, fingers 1-5 x segments 1-3
  /// The left hand's bone of finger f (1 thumb .. 5 little), segment k (1 proximal .. 3 distal).
  int finger_bone(int f, int k) const { return hand_bones_[5 + 3 * (f - 1) + (k - 1)]; }
  int wrist_bone() const { return hand_bones_[0]; }
  /// The left hand's metacarpal bone of finger f (2 index .. 5 little).
  int metacarpal_bone(int f) const { return hand_bones_[f - 1]; }
  struct Limb {
    std::vector<int> bones;       // upper to lower
    std::vector<double> weight;   // per vertex: skin weight of those bones
    bool arm = false;
  };
  /// Thickens each limb of the posed vertices about its bones: the offset from the nearest
  /// point of the limb's bones grows by the limb's factor, blended by skin weight.
  void thicken_limbs(std::vector<Vec3>& posed, const std::vector<Affine>& tr, const std::vector<Vec3>& joints,
                     double arms, double legs) const;
  /// Squares the head of the posed vertices toward its bounding box (head_frame): each vertex's
  /// offset from the box's centre is scaled by (|u|_2 / |u|_inf)^amount, u the offset in
  /// half-extents, blended by `weight` (per vertex, in [0, 1]); amount 1 turns an ellipsoid
  /// into its box.
  void square_head(std::vector<Vec3>& posed, const std::vector<Affine>& tr, const std::vector<Vec3>& joints,
                   const std::vector<double>& weight, double amount) const;
  /// Shortens the neck of the posed vertices to `factor` of its length (neck joint to head
  /// joint): the head and the bones below it (`tr`, so the skeleton follows) move down the neck,
  /// the neck's vertices by their height along it, blended by their skin weight of the neck and
  /// head bones.
  void shorten_neck(std::vector<Vec3>& posed, std::vector<Affine>& tr, const std::vector<Vec3>& joints,
                    double factor) const;
  /// The clothes of a clothed body (seeded apart): vertices and faces appended to `vertices`
  /// and `faces` (the body's), the body faces the clothes hide removed.
  void dress(Random& rng, const std::vector<Vec3>& rest, std::vector<Vec3>& vertices, std::vector<Triangle>& faces) const;
  /// The head's frame on the posed (and grown) vertices, for hair.
  HeadFrame head_frame(const std::vector<Vec3>& posed, const std::vector<Affine>& tr, const std::vector<Vec3>& joints) const;
  std::vector<ClothesProxy> clothes_;  // loaded when clothed_share > 0
  std::vector<Limb> limbs_;          // left arm, right arm, left leg, right leg
  std::vector<int> head_bones_;      // the head's bone and the bones below it
  std::vector<double> head_weight_;  // per vertex: skin weight of the head and the bones below it
  std::vector<double> neck_head_weight_;  // per vertex: skin weight of the neck's bones, the head and below
  double chin_drop_ = 0;             // rest depth of the lowest head vertex below the head joint, along the head bone
};

}  // namespace supple
