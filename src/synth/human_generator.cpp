#include "synth/human_generator.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/errors.h"
#include "geometry/triangle_distance.h"
#include "core/random.h"
#include "geometry/primitive_shapes.h"

namespace supple {

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kDecimetre = 0.1;  // MakeHuman units -> metres

Mat3 euler(double x, double y, double z) {  // degrees; twist about y, then flex about x, then z
  return (Eigen::AngleAxisd(z * kDeg, Vec3::UnitZ()) * Eigen::AngleAxisd(x * kDeg, Vec3::UnitX()) *
          Eigen::AngleAxisd(y * kDeg, Vec3::UnitY()))
      .toRotationMatrix();
}

MacroShape sample_macro(Random& rng) {
  MacroShape s;
  s.gender = rng.uniform();
  s.age = rng.uniform(0.12, 1.0);  // from about 8 years to old age
  s.muscle = rng.uniform();
  s.weight = rng.uniform();
  s.height = rng.uniform();
  s.proportions = rng.uniform();
  return s;
}

}  // namespace

HumanGenerator::HumanGenerator(const MakeHumanModel& model, HumanGeneratorOptions options)
    : model_(model), options_(options) {
  if (options_.clothed_share > 0) clothes_ = load_clothes(model_.directory() / "clothes", model_.num_vertices());
  const auto b = [&](const std::string& n) { return model_.bone(n); };
  // Left-side ranges in degrees about the rest frame (x: flexion, y: twist, z: abduction);
  // right-side ranges are mirrored (y and z negated).
  struct Spec {
    const char* bone;
    double x0, x1, y0, y1, z0, z1;
    bool sided;
  };
  const Spec specs[] = {
      {"upperleg01", -95, 25, -30, 30, -25, 45, true},  {"lowerleg01", 0, 130, 0, 0, 0, 0, true},
      {"foot", -25, 35, -10, 10, -15, 15, true},        {"spine03", -10, 25, -15, 15, -10, 10, false},
      {"spine02", -10, 20, -15, 15, -10, 10, false},    {"spine01", -10, 20, -15, 15, -10, 10, false},
      {"neck01", -20, 30, -30, 30, -15, 15, false},     {"head", -20, 25, -35, 35, -15, 15, false},
      {"clavicle", -10, 10, -10, 10, -10, 20, true},    {"upperarm01", -100, 45, -60, 60, -50, 100, true},
      {"lowerarm01", -140, 0, -40, 40, 0, 0, true},     {"wrist", -60, 60, -20, 20, -30, 30, true}};
  for (const Spec& s : specs) {
    if (!s.sided) {
      body_limits_.push_back({b(s.bone), {s.x0, s.x1}, {s.y0, s.y1}, {s.z0, s.z1}});
      continue;
    }
    body_limits_.push_back({b(std::string(s.bone) + ".L"), {s.x0, s.x1}, {s.y0, s.y1}, {s.z0, s.z1}});
    body_limits_.push_back({b(std::string(s.bone) + ".R"), {s.x0, s.x1}, {-s.y1, -s.y0}, {-s.z1, -s.z0}});
  }
  // bone whose head is each SMPL joint, in the body layout's order (pelvis: root's tail)
  const char* smpl[24] = {"root", "upperleg01.L", "upperleg01.R", "spine03", "lowerleg01.L", "lowerleg01.R",
                          "spine02", "foot.L", "foot.R", "spine01", "toe3-1.L", "toe3-1.R", "neck01",
                          "clavicle.L", "clavicle.R", "head", "upperarm01.L", "upperarm01.R", "lowerarm01.L",
                          "lowerarm01.R", "wrist.L", "wrist.R", "finger3-1.L", "finger3-1.R"};
  for (const char* n : smpl) smpl_bones_.push_back(b(n));
  head_bone_ = b("head");
  for (std::size_t k = 0; k < model_.bones().size(); ++k) {
    const std::string& name = model_.bones()[k].name;
    if (name.size() > 2 && name.compare(name.size() - 2, 2, ".R") == 0)
      right_of_left_.push_back({b(name.substr(0, name.size() - 2) + ".L"), int(k)});
  }
  hand_bones_.push_back(b("wrist.L"));
  for (int k = 1; k <= 4; ++k) hand_bones_.push_back(b("metacarpal" + std::to_string(k) + ".L"));
  for (int f = 1; f <= 5; ++f)
    for (int k = 1; k <= 3; ++k) hand_bones_.push_back(b("finger" + std::to_string(f) + "-" + std::to_string(k) + ".L"));
  std::vector<char> below_head(model_.bones().size(), 0);
  std::vector<int> neck_head;
  for (std::size_t k = 0; k < model_.bones().size(); ++k) {  // parents precede children
    const int parent = model_.bones()[k].parent;
    below_head[k] = int(k) == head_bone_ || (parent >= 0 && below_head[parent]);
    if (below_head[k]) head_bones_.push_back(int(k));
    if (below_head[k] || model_.bones()[k].name.rfind("neck", 0) == 0) neck_head.push_back(int(k));
  }
  for (const bool left : {true, false}) {
    const std::string side = left ? ".L" : ".R";
    hanging_arms_.push_back({left, b("upperarm01" + side), b("lowerarm01" + side), model_.bones()[b("clavicle" + side)].parent});
  }
  head_weight_ = model_.weight_of(head_bones_);
  neck_head_weight_ = model_.weight_of(neck_head);
  for (const char* side : {".L", ".R"})
    for (const bool arm : {true, false}) {
      Limb l;
      l.arm = arm;
      for (const char* n : arm ? std::vector<const char*>{"upperarm01", "upperarm02", "lowerarm01", "lowerarm02"}
                               : std::vector<const char*>{"upperleg01", "upperleg02", "lowerleg01", "lowerleg02"})
        l.bones.push_back(b(std::string(n) + side));
      l.weight = model_.weight_of(l.bones);
      limbs_.push_back(std::move(l));
    }
  const MakeHumanBone& head = model_.bones()[b("head")];
  const std::vector<Vec3> rest = model_.shape({});
  const std::vector<Vec3> joints = model_.joint_positions(rest);
  const Vec3 up = (joints[head.tail] - joints[head.head]).normalized();
  for (std::size_t v = 0; v < rest.size(); ++v)
    if (head_weight_[v] > 0.5) chin_drop_ = std::max(chin_drop_, -(rest[v] - joints[head.head]).dot(up));
}

std::vector<double> HumanGenerator::bone_stretch(Random& rng, const std::vector<std::string>& prefixes) const {
  std::vector<double> s(model_.bones().size(), 1.0);
  for (std::size_t b = 0; b < s.size(); ++b)
    for (const std::string& p : prefixes)
      if (model_.bones()[b].name.rfind(p, 0) == 0) s[b] = 1 + options_.bone_jitter * rng.uniform(-1, 1);
  return s;
}

void HumanGenerator::thicken_limbs(std::vector<Vec3>& posed, const std::vector<Affine>& tr,
                                   const std::vector<Vec3>& joints, double arms, double legs) const {
  for (const Limb& l : limbs_) {
    const double grow = (l.arm ? arms : legs) - 1;
    std::vector<std::pair<Vec3, Vec3>> segments;
    for (int b : l.bones) {
      const MakeHumanBone& bone = model_.bones()[b];
      segments.push_back({tr[b](joints[bone.head]), tr[b](joints[bone.tail])});
    }
    for (std::size_t v = 0; v < posed.size(); ++v) {
      if (l.weight[v] <= 0) continue;
      Vec3 nearest = segments[0].first;
      double best = std::numeric_limits<double>::infinity();
      for (const auto& [a, c] : segments) {
        const Vec3 q = closest_point_on_segment(posed[v], a, c);
        if ((posed[v] - q).squaredNorm() < best) best = (posed[v] - q).squaredNorm(), nearest = q;
      }
      posed[v] += grow * l.weight[v] * (posed[v] - nearest);
    }
  }
}

void HumanGenerator::square_head(std::vector<Vec3>& posed, const std::vector<Affine>& tr,
                                 const std::vector<Vec3>& joints, const std::vector<double>& weight,
                                 double amount) const {
  const HeadFrame f = head_frame(posed, tr, joints);
  const Vec3 side = f.up.cross(f.forward);
  for (std::size_t v = 0; v < weight.size(); ++v) {
    if (weight[v] <= 0) continue;
    const Vec3 d = posed[v] - f.centre;
    const Vec3 u(d.dot(side) / f.half.x(), d.dot(f.up) / f.half.y(), d.dot(f.forward) / f.half.z());
    const double inf = u.cwiseAbs().maxCoeff();
    if (!(inf > 0)) continue;
    posed[v] += weight[v] * (std::pow(u.norm() / inf, amount) - 1) * d;
  }
}

void HumanGenerator::shorten_neck(std::vector<Vec3>& posed, std::vector<Affine>& tr, const std::vector<Vec3>& joints,
                                  double factor) const {
  const int neck = smpl_bones_[12];  // neck01, whose head is the SMPL neck joint
  const Vec3 top = tr[head_bone_](joints[model_.bones()[head_bone_].head]);
  const Vec3 base = tr[neck](joints[model_.bones()[neck].head]);
  const double length = (top - base).norm();
  if (!(length > 0)) return;
  const Vec3 along = (top - base) / length, drop = (1 - factor) * (top - base);
  for (std::size_t v = 0; v < neck_head_weight_.size(); ++v) {
    const double s = std::clamp((posed[v] - base).dot(along) / length, 0.0, 1.0);
    posed[v] -= neck_head_weight_[v] * s * drop;
  }
  for (int b : head_bones_) tr[b].t -= drop;
}

void HumanGenerator::dress(Random& rng, const std::vector<Vec3>& rest, std::vector<Vec3>& vertices,
                           std::vector<Triangle>& faces) const {
  const auto pick = [&](const std::string& kind, double share) -> const ClothesProxy* {
    std::vector<const ClothesProxy*> of;
    for (const ClothesProxy& c : clothes_)
      if (c.kind == kind) of.push_back(&c);
    const double u = rng.uniform();
    const std::size_t k = rng.index(std::max<std::size_t>(of.size(), 1));
    return of.empty() || u >= share ? nullptr : of[k];
  };
  std::vector<const ClothesProxy*> worn;
  for (const auto& [kind, share] : {std::pair<const char*, double>{"suit", 0.85}, {"shoes", 0.7}, {"hat", 0.25}})
    if (const ClothesProxy* c = pick(kind, share)) worn.push_back(c);
  const std::vector<Vec3> body(vertices.begin(), vertices.begin() + std::ptrdiff_t(rest.size()));
  std::vector<char> hidden(rest.size(), 0);
  for (const ClothesProxy* c : worn) {
    for (int v : c->hidden) hidden[v] = 1;
    const int base = int(vertices.size());
    for (const Vec3& x : fit_clothes(*c, rest, body)) vertices.push_back(x);
    for (const Triangle& t : c->faces) faces.push_back({base + t[0], base + t[1], base + t[2]});
  }
  std::vector<Triangle> kept;
  for (const Triangle& t : faces)
    if (std::size_t(t[0]) >= rest.size() || !(hidden[t[0]] || hidden[t[1]] || hidden[t[2]])) kept.push_back(t);
  faces = std::move(kept);
}

HeadFrame HumanGenerator::head_frame(const std::vector<Vec3>& posed, const std::vector<Affine>& tr,
                                     const std::vector<Vec3>& joints) const {
  const MakeHumanBone& head = model_.bones()[head_bone_];
  const Affine& ht = tr[head_bone_];
  HeadFrame f;
  f.up = (ht(joints[head.tail]) - ht(joints[head.head])).normalized();
  const Vec3 facing = ht.A * Vec3::UnitZ();  // the base mesh faces +z
  f.forward = (facing - facing.dot(f.up) * f.up).normalized();
  f.down = -Vec3::UnitY();
  const Vec3 side = f.up.cross(f.forward);
  // the bounding box of the head's vertices (skin weight above 0.5) in (side, up, forward)
  const Vec3 origin = ht(joints[head.head]);
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (std::size_t v = 0; v < head_weight_.size(); ++v) {
    if (head_weight_[v] <= 0.5) continue;
    const Vec3 d = posed[v] - origin, c(d.dot(side), d.dot(f.up), d.dot(f.forward));
    lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
  }
  const Vec3 mid = 0.5 * (lo + hi);
  f.centre = origin + mid.x() * side + mid.y() * f.up + mid.z() * f.forward;
  f.half = 0.5 * (hi - lo);
  const int root = smpl_bones_[0];  // the SMPL pelvis: the tail of its bone, as in body()
  f.fall_room = std::max(0.0, f.centre.y() - tr[root](joints[model_.bones()[root].tail]).y());
  return f;
}

Mat3 HumanGenerator::world_rotation(const std::vector<Mat3>& rot, int bone) const {
  Mat3 q = Mat3::Identity();
  for (int b = bone; b >= 0; b = model_.bones()[b].parent) q = rot[b] * q;
  return q;
}

void HumanGenerator::hang_arms(std::vector<Mat3>& rot, const std::vector<Vec3>& joints, Random& rng) const {
  for (const HangingArm& a : hanging_arms_) {
    const double side = a.left ? 1 : -1;  // the right arm's angles mirrored (y and z negated)
    const double swing = rng.uniform(kArmsDownSwing[0], kArmsDownSwing[1]);
    const double twist = rng.uniform(-kArmsDownTwist, kArmsDownTwist);
    const double abduction = rng.uniform(kArmsDownAbduction[0], kArmsDownAbduction[1]);
    rot[a.upper] = euler(swing, side * twist, side * abduction);
    // the elbow bends about the hinge across the posed upper arm and the chest's forward
    // direction, so the forearm comes forward as a hanging arm's does (rotations are given in
    // the rest frame: the hinge is taken back through the bones above the forearm)
    const MakeHumanBone& upper = model_.bones()[a.upper];
    const Mat3 chest = world_rotation(rot, a.chest);
    const Mat3 above = world_rotation(rot, model_.bones()[a.fore].parent);
    const Vec3 arm = above * (joints[model_.bones()[a.fore].head] - joints[upper.head]);
    const Vec3 hinge = arm.cross(chest * Vec3::UnitZ()).normalized();  // the base mesh faces +z
    const double bend = rng.uniform(kArmsDownElbow[0], kArmsDownElbow[1]);
    rot[a.fore] = Eigen::AngleAxisd(bend * kDeg, above.transpose() * hinge).toRotationMatrix();
  }
}

void HumanGenerator::mirror_right_side(std::vector<Mat3>& rot, std::vector<double>& stretch) const {
  const Mat3 flip = Vec3(-1, 1, 1).asDiagonal();  // the base mesh's midplane is x = 0
  for (const auto& [left, right] : right_of_left_) {
    rot[right] = flip * rot[left] * flip;
    stretch[right] = stretch[left];
  }
}

GeneratedShape HumanGenerator::body(std::uint64_t seed) const {
  Random rng(seed);
  // chibi proportions come from a stream of their own: every other body stays as it was
  Random chibi_rng(seed ^ 0x6368696269ull);
  const bool chibi = options_.chibi_share > 0 && chibi_rng.uniform() < options_.chibi_share;
  Random blocky_rng(seed ^ 0x626c6f636b79ull);
  const bool blocky = chibi && options_.blocky_share > 0 && blocky_rng.uniform() < options_.blocky_share;
  Random long_rng(seed ^ 0x6c6f6e67ull);
  const bool long_limbed =
      chibi && options_.long_limbed_share > 0 && long_rng.uniform() < options_.long_limbed_share;
  Random symmetric_rng(seed ^ 0x73796d6dull);
  const bool symmetric = options_.symmetric_share > 0 && symmetric_rng.uniform() < options_.symmetric_share;
  Random arms_rng(seed ^ 0x61726d73ull);
  const bool arms_down = options_.arms_down_share > 0 && arms_rng.uniform() < options_.arms_down_share;
  const std::vector<Vec3> rest = model_.shape(sample_macro(rng));
  const std::vector<Vec3> joints = model_.joint_positions(rest);
  std::vector<Mat3> rot(model_.bones().size(), Mat3::Identity());
  const double drawn_mode = rng.uniform();
  const double mode = chibi || symmetric ? 0.75 : drawn_mode;  // the bind pose of rigged assets
  const double k = options_.pose_strength;
  for (const JointLimit& l : body_limits_) {
    double lo[3] = {l.x[0], l.y[0], l.z[0]}, hi[3] = {l.x[1], l.y[1], l.z[1]};
    const std::string& name = model_.bones()[l.bone].name;
    const bool leg = name.rfind("upperleg01", 0) == 0, knee = name.rfind("lowerleg01", 0) == 0;
    const bool arm = name.rfind("upperarm01", 0) == 0;
    const double side = name.back() == 'R' ? -1 : 1;
    if (mode < 0.3) {  // everyday: the middle half of every range
      for (int a = 0; a < 3; ++a) {
        const double c = 0.5 * (lo[a] + hi[a]), h = 0.25 * (hi[a] - lo[a]);
        lo[a] = c - h, hi[a] = c + h;
      }
    } else if (mode < 0.5) {  // sitting
      if (leg) lo[0] = -110, hi[0] = -70;
      if (knee) lo[0] = 70, hi[0] = 120;
    } else if (mode < 0.65) {  // arms against the torso, legs crossed
      if (arm) lo[2] = hi[2] = 0, lo[2] = side > 0 ? -50 : 30, hi[2] = side > 0 ? -30 : 50;
      if (leg) lo[2] = side > 0 ? -25 : 10, hi[2] = side > 0 ? -10 : 25;
    } else if (mode < 0.85) {  // bind pose of rigged assets: T- to A-pose, legs straight
      for (int a = 0; a < 3; ++a) lo[a] = -5, hi[a] = 5;
      if (arm) lo[2] = side > 0 ? -10 : -50, hi[2] = side > 0 ? 50 : 10;
      if (leg) lo[2] = side > 0 ? -3 : -10, hi[2] = side > 0 ? 10 : 3;
    }
    double e[3];
    for (int a = 0; a < 3; ++a) e[a] = k * rng.uniform(lo[a], hi[a]);
    const bool midline = name.size() < 2 || (name.compare(name.size() - 2, 2, ".L") != 0 && name.compare(name.size() - 2, 2, ".R") != 0);
    if (symmetric && midline) e[1] = e[2] = 0;  // a twist or a lean about the midplane's normal breaks the mirror
    rot[l.bone] = euler(e[0], e[1], e[2]);
  }
  if (arms_down) hang_arms(rot, joints, arms_rng);
  std::vector<double> stretch =
      bone_stretch(rng, {"upperleg", "lowerleg", "foot", "upperarm", "lowerarm", "neck", "spine", "clavicle"});
  if (symmetric) mirror_right_side(rot, stretch);
  // stylised game characters: the head grows about the level of its lowest point (so it stays
  // on the shoulders); legs and arms shorten (the upper bone's stretch carries down the limb)
  const bool stylised = rng.uniform() < options_.stylised_share || chibi;
  double head_growth = 0;
  if (stylised) {
    head_growth = rng.uniform(0.1, std::max(0.1, options_.max_head_scale - 1));
    const double lo = std::min(1.0, options_.min_limb_scale);
    double legs = rng.uniform(lo, 1.0), arms = rng.uniform(lo, 1.0);
    if (chibi) {
      head_growth = chibi_rng.uniform(1.5, 3.5);
      legs = chibi_rng.uniform(0.4, 0.7), arms = chibi_rng.uniform(0.4, 0.7);
      // drawn after the chibi stream's own draws, so the other chibi bodies stay as they were
      if (long_limbed) legs = long_rng.uniform(kLongLimbMin, 1.0), arms = long_rng.uniform(kLongLimbMin, 1.0);
    }
    for (std::size_t b = 0; b < stretch.size(); ++b) {
      const std::string& name = model_.bones()[b].name;
      if (name.rfind("upperleg01", 0) == 0) stretch[b] *= legs;
      if (name.rfind("upperarm01", 0) == 0) stretch[b] *= arms;
    }
  }
  std::vector<Affine> tr = model_.bone_transforms(joints, rot, stretch);
  std::vector<Vec3> posed = model_.skin(rest, tr);
  if (chibi) {
    double arms = chibi_rng.uniform(1.2, 1.8), legs = chibi_rng.uniform(1.2, 1.8);
    if (long_limbed) {
      arms = long_rng.uniform(kLongLimbThickMin, kLongLimbThickMax);
      legs = long_rng.uniform(kLongLimbThickMin, kLongLimbThickMax);
    }
    thicken_limbs(posed, tr, joints, arms, legs);
  }
  if (stylised) {
    const MakeHumanBone& head = model_.bones()[head_bone_];
    const Affine& ht = tr[head_bone_];
    const Vec3 base = ht(joints[head.head]), up = (ht(joints[head.tail]) - base).normalized();
    const Vec3 anchor = base - chin_drop_ * up;
    // a chibi head grows by far more, and a skin weight below 1 would shear it into a funnel:
    // its growth saturates from a weight of 0.6 up and fades out over the lowest quarter of the
    // head, so the head stays round and the neck a neck
    const double head_height = (ht(joints[head.tail]) - base).norm() + chin_drop_;
    const auto smooth = [](double t) {
      t = std::clamp(t, 0.0, 1.0);
      return t * t * (3 - 2 * t);
    };
    std::vector<double> weight(posed.size());
    for (std::size_t v = 0; v < posed.size(); ++v) {
      double& w = weight[v] = head_weight_[v];
      if (chibi) w = smooth((w - 0.2) / 0.4) * smooth((posed[v] - anchor).dot(up) / (head_height / 4));
      posed[v] += head_growth * w * (posed[v] - anchor);
    }
    if (blocky) square_head(posed, tr, joints, weight, blocky_rng.uniform(kBlockyHeadMin, 1.0));
  }
  if (blocky) shorten_neck(posed, tr, joints, blocky_rng.uniform(kBlockyNeckMin, kBlockyNeckMax));

  GeneratedShape s;
  s.category = Category::body;
  Random clothes_rng(seed ^ 0x636c6f746865ull);
  std::vector<Triangle> faces = model_.body_faces();
  if (options_.clothed_share > 0 && clothes_rng.uniform() < options_.clothed_share) dress(clothes_rng, rest, posed, faces);
  Random hair_rng(seed ^ 0x68616972ull);
  if (options_.hair_share > 0 && hair_rng.uniform() < options_.hair_share) {
    const Mesh hair = hair_volumes(head_frame(posed, tr, joints), hair_rng);
    const int base = int(posed.size());
    posed.insert(posed.end(), hair.vertices.begin(), hair.vertices.end());
    for (const Triangle& t : hair.faces) faces.push_back({base + t[0], base + t[1], base + t[2]});
  }
  s.mesh = compact_mesh(posed, faces);
  for (Vec3& v : s.mesh.vertices) v *= kDecimetre;
  const CategoryLayout layout = category_layout(Category::body);
  for (int j = 0; j < layout.num_joints(); ++j) {
    const MakeHumanBone& bone = model_.bones()[smpl_bones_[j]];
    const Vec3 p = j == 0 ? tr[smpl_bones_[j]](joints[bone.tail]) : tr[smpl_bones_[j]](joints[bone.head]);
    s.skeleton.joints.push_back({layout.joint_names[j], layout.parents[j], kDecimetre * p, true, 1});
  }
  s.skeleton.category = "body";
  return s;
}

void HumanGenerator::anatomical_knuckles(std::vector<Vec3>& joints) const {
  for (int f = 2; f <= 5; ++f) {
    const MakeHumanBone& proximal = model_.bones()[finger_bone(f, 1)];
    const MakeHumanBone& middle = model_.bones()[finger_bone(f, 2)];
    const MakeHumanBone& distal = model_.bones()[finger_bone(f, 3)];
    const Vec3 pip = joints[middle.head];
    const Vec3 back = (joints[proximal.head] - pip).normalized();
    if (back.allFinite())
      joints[proximal.head] = pip + kProximalToMiddlePhalanx * (joints[distal.head] - pip).norm() * back;
  }
}

std::vector<Vec3> HumanGenerator::metacarpal_bases(const std::vector<Vec3>& joints) const {
  Vec3 heads = Vec3::Zero(), knuckles = Vec3::Zero();
  for (int f = 2; f <= 5; ++f) {
    heads += joints[model_.bones()[metacarpal_bone(f)].head] / 4;
    knuckles += joints[model_.bones()[finger_bone(f, 1)].head] / 4;
  }
  std::vector<Vec3> out;
  for (int f = 2; f <= 5; ++f) out.push_back(heads + kMetacarpalBaseSpread * (joints[model_.bones()[finger_bone(f, 1)].head] - knuckles));
  return out;
}

GeneratedShape HumanGenerator::hand(std::uint64_t seed) const {
  Random rng(seed ^ 0x68616e64ull);
  const std::vector<Vec3> rest = model_.shape(sample_macro(rng));
  std::vector<Vec3> joints = model_.joint_positions(rest);
  anatomical_knuckles(joints);
  std::vector<Mat3> rot(model_.bones().size(), Mat3::Identity());
  const Vec3 wrist = joints[model_.bones()[wrist_bone()].head];
  const double mode = rng.uniform();
  const double k = options_.pose_strength;
  double fan = rng.uniform(0, 7);  // open hands: degrees per finger away from the middle one
  // splayed hands come from a stream of their own: the other hands are drawn as before
  Random splay_rng(seed ^ 0x73706c6179ull);
  const bool splayed = options_.splayed_share > 0 && splay_rng.uniform() < options_.splayed_share;
  if (splayed) fan = splay_rng.uniform(8, 15);
  for (int f = 1; f <= 5; ++f) {
    // curl axis: normal of the plane through the wrist, the knuckle and the fingertip, signed so
    // that positive angles move the tip toward the palm (the side the rest pose curls to)
    const int b1 = finger_bone(f, 1);
    const int b3 = finger_bone(f, 3);
    const Vec3 knuckle = joints[model_.bones()[b1].head], tip = joints[model_.bones()[b3].tail];
    const Vec3 line = (knuckle - wrist).normalized();
    Vec3 palm = (tip - wrist) - line * line.dot(tip - wrist);
    // pose mix: fists 20 %, open hands 35 % (flat or fanned, the usual bind pose of rigged hand
    // assets and scans), pinches 15 %, and any curl per joint for the rest
    const bool fist = !splayed && mode < 0.2, open = splayed || (mode >= 0.2 && mode < 0.55);
    const bool pinch = !splayed && mode >= 0.55 && mode < 0.7 && f <= 2;
    for (int s = 1; s <= 3; ++s) {
      const int b = finger_bone(f, s);
      const MakeHumanBone& bone = model_.bones()[b];
      const Vec3 dir = (joints[bone.tail] - joints[bone.head]).normalized();
      Vec3 axis = dir.cross(palm).normalized();
      if (!axis.allFinite()) axis = Vec3::UnitX();
      const Vec3 spread = axis.cross(dir).normalized();
      double curl = rng.uniform(-10, 90);
      if (fist) curl = rng.uniform(60, 100);
      if (open) curl = rng.uniform(-15, 10);
      if (pinch) curl = rng.uniform(30, 60);
      const double abduct = s == 1 ? rng.uniform(-15, 15) * (open ? 0.3 : 1.0) + (open ? fan * (3 - f) : 0.0) : 0.0;
      rot[b] = (Eigen::AngleAxisd(k * abduct * kDeg, spread) * Eigen::AngleAxisd(k * curl * kDeg, axis)).toRotationMatrix();
    }
  }
  std::vector<double> stretch = bone_stretch(rng, {"finger", "metacarpal"});
  // varied hands come from a stream of their own too
  Random varied_rng(seed ^ 0x766172696564ull);
  if (options_.varied_share > 0 && varied_rng.uniform() < options_.varied_share) {
    const double hand_factor = varied_rng.uniform(kVariedFingerMin, kVariedFingerMax);
    for (int f = 1; f <= 5; ++f) stretch[finger_bone(f, 1)] *= hand_factor * varied_rng.uniform(0.95, 1.05);
  }
  const auto tr = model_.bone_transforms(joints, rot, stretch);
  const std::vector<Vec3> posed = model_.skin(rest, tr);

  // the hand, and for 60 % of them the forearm up to 2-9 cm from the wrist (as scans and most
  // hand assets have it)
  const std::vector<double> w = model_.weight_of(hand_bones_);
  const Vec3 wrist_posed = tr[wrist_bone()](wrist);
  const double forearm = rng.uniform() < 0.6 ? rng.uniform(0.2, 0.9) : 0.0;  // decimetres
  const auto kept = [&](int v) { return w[v] >= 0.5 || (posed[v] - wrist_posed).norm() < forearm; };
  std::vector<Triangle> faces;
  for (const Triangle& t : model_.body_faces())
    if (kept(t[0]) && kept(t[1]) && kept(t[2])) faces.push_back(t);
  GeneratedShape s;
  s.category = Category::hand;
  s.mesh = compact_mesh(posed, faces);
  const CategoryLayout layout = category_layout(Category::hand);
  s.skeleton.category = "hand";
  const Affine& wt = tr[wrist_bone()];
  s.skeleton.joints.push_back({layout.joint_names[0], -1, wt(wrist), true, 1});
  // layout order: the thumb from its metacarpal (finger1-1), each finger from the base of its
  // metacarpal bone, then the heads of its three phalanges and the tip
  const std::vector<Vec3> bases = metacarpal_bases(joints);
  const auto label = [&](const Vec3& posed_pos) {
    const int j = int(s.skeleton.joints.size());
    s.skeleton.joints.push_back({layout.joint_names[j], layout.parents[j], posed_pos, true, 1});
  };
  for (int f = 1; f <= 5; ++f) {
    if (f > 1) label(tr[metacarpal_bone(f)](bases[std::size_t(f - 2)]));
    for (int q = 1; q <= 3; ++q) {
      const int b = finger_bone(f, q);
      label(tr[b](joints[model_.bones()[b].head]));
    }
    // the tip: back from the distal bone's end by the finger's radius (kFingertipInset)
    const int b = finger_bone(f, 3);
    const Vec3 head = tr[b](joints[model_.bones()[b].head]), tail = tr[b](joints[model_.bones()[b].tail]);
    const double length = (tail - head).norm();
    const double inset = std::min(kFingertipInset * distance_to_mesh_brute_force(head, s.mesh), 0.5 * length);
    label(length > 0 ? Vec3(tail - inset / length * (tail - head)) : tail);
  }
  SUPPLE_CHECK(int(s.skeleton.joints.size()) == layout.num_joints(), "hand: one label per layout joint");
  const bool mirror = rng.uniform() < 0.5;
  for (Vec3& v : s.mesh.vertices) v = kDecimetre * Vec3(mirror ? -v.x() : v.x(), v.y(), v.z());
  for (Joint& j : s.skeleton.joints) j.pos = kDecimetre * Vec3(mirror ? -j.pos.x() : j.pos.x(), j.pos.y(), j.pos.z());
  if (mirror)
    for (Triangle& t : s.mesh.faces) std::swap(t[1], t[2]);
  return s;
}

}  // namespace supple
