#include "train/training_sample.h"

#include <Eigen/Geometry>
#include <algorithm>

#include "core/errors.h"
#include "core/random.h"
#include "geometry/canonical_frame.h"
#include "profile/image_pooling.h"
#include "profile/profile_noise.h"
#include "profile/spherical_profile.h"
#include "profile/zoom_view.h"
#include "synth/mesh_augment.h"

namespace supple {

namespace {

struct CanonicalSurface {
  Mesh mesh;                 // canonical, under the frame's random perturbation
  std::vector<Vec3> joints;  // layout order, canonical
};

CanonicalSurface canonical_surface(const ShapeSource& source, std::uint64_t seed, const SampleOptions& o, Random& rng) {
  GeneratedShape shape = source(seed);
  if (o.augment) augment_shape(shape.mesh, shape.skeleton, draw_augmentation(o, rng), seed);
  const CanonicalFrame frame = estimate_canonical_frame(shape.mesh);
  Vec3 axis;
  for (int c = 2; c >= 0; --c) axis[c] = rng.normal();  // z first: the order these draws have always had
  axis.normalize();
  const Mat3 jitter = Eigen::AngleAxisd(rng.uniform(0, o.frame_jitter_deg) * M_PI / 180, axis).toRotationMatrix();
  CanonicalSurface c;
  c.mesh = to_canonical(shape.mesh, frame);
  for (Vec3& v : c.mesh.vertices) v = jitter * v;
  for (const Joint& j : shape.skeleton.joints) c.joints.push_back(jitter * frame.to_canonical(j.pos));
  return c;
}

/// A surface's images at profile_size, with the image noise of augment, pooled to heatmap_size.
ImageStack sample_profile(const Mesh& mesh, const SampleOptions& o, std::uint64_t seed, Random& rng) {
  ProfileOptions po;
  po.rows = po.cols = o.profile_size;
  po.variant = o.profile;
  ImageStack profile = convert_to_profile(mesh, po);
  if (o.augment && rng.uniform() < 0.3) {
    ProfileNoiseOptions n;
    n.gaussian = rng.uniform(0, 0.01);
    n.salt_pepper = rng.uniform(0, 0.01);
    add_profile_noise(profile, n, seed);
  }
  return average_pool(profile, o.profile_size / o.heatmap_size);
}

/// A joint moved by a small random offset (heatmap pixels), as a network would misplace it.
Spherical perturbed(const Spherical& s, double pixels, const HeatmapOptions& h, Random& rng) {
  Spherical p = s;
  p.rho = std::clamp(p.rho + rng.normal() * pixels / h.rows, 0.0, 1.0);
  p.theta = std::clamp(p.theta + rng.normal() * pixels * M_PI / h.rows, 0.0, M_PI);
  p.phi = std::fmod(p.phi + rng.normal() * pixels * 2 * M_PI / h.rows + 4 * M_PI, 2 * M_PI);
  return p;
}

/// Heatmap of joints, optionally perturbed in position and amplitude (teacher forcing).
ImageStack noisy_heatmap(const std::vector<Spherical>& joints, const SampleOptions& o, Random& rng) {
  const HeatmapOptions maps = sample_heatmaps(o);
  if (!o.augment) return joint_heatmap(joints, maps);
  std::vector<Spherical> moved;
  for (const Spherical& j : joints) moved.push_back(perturbed(j, rng.uniform(0, 1.0), maps, rng));
  ImageStack h = joint_heatmap(moved, maps);
  const float gain = float(rng.uniform(0.7, 1.0));
  for (float& v : h.data) v *= gain;
  return h;
}

void put(ImageStack& dst, int channel, const ImageStack& src) {
  std::copy(src.data.begin(), src.data.end(), dst.data.begin() + std::size_t(channel) * dst.rows * dst.cols);
}

Spherical random_ball_point(Random& rng) {
  for (;;) {
    Vec3 p;
    for (int c = 2; c >= 0; --c) p[c] = rng.uniform(-1, 1);  // z first: the order these draws have always had
    if (p.norm() <= 1) return to_spherical(p / 1.1);
  }
}

}  // namespace

AugmentOptions draw_augmentation(const SampleOptions& o, Random& rng) {
  AugmentOptions a;
  const double r = rng.uniform();
  if (r < 0.15) a.holes = rng.uniform(0.02, 0.12);
  else if (r < 0.3) a.normal_offset = rng.uniform(0.0005, 0.003);
  else if (r < 0.3 + kMinPartialScanShare) a.partial_scan = true;
  else if (r < 0.5) a.extra_components = int(rng.index(4)) + 1;
  else if (r < 0.6) a.delete_vertices = rng.uniform(0.02, 0.1);
  else if (r < 0.7) a.decimate = rng.uniform(0.008, 0.025);  // low-poly assets: ~5K down to ~1K vertices
  else if (r < 0.7 + o.partial_scan_share - kMinPartialScanShare) a.partial_scan = true;
  return a;
}

Module parse_module(const std::string& n) {
  if (n == "locnet") return Module::locnet;
  if (n == "eraser") return Module::eraser;
  if (n == "filter") return Module::filter;
  if (n == "mounter") return Module::mounter;
  if (n == "joints") return Module::joints;
  if (n == "zoom") return Module::zoom;
  throw InvalidArgument("unknown module '" + n + "' (expected locnet, eraser, filter, mounter, joints or zoom)");
}
const char* module_name(Module m) {
  return m == Module::locnet ? "locnet" : m == Module::eraser ? "eraser" : m == Module::filter ? "filter"
         : m == Module::mounter ? "mounter" : m == Module::joints ? "joints" : "zoom";
}

int module_input_channels(Module m, const CategoryLayout& l) {
  return m == Module::locnet || m == Module::joints || m == Module::zoom ? 3 : m == Module::eraser ? 6 : m == Module::filter ? 9 : 3 * l.num_branches();
}
HeatmapOptions sample_heatmaps(const SampleOptions& o) {
  HeatmapOptions h;
  h.rows = h.cols = o.heatmap_size;
  h.sigma = o.sigma;
  h.frame = heatmap_frame(o.profile);
  return h;
}

int module_output_channels(Module m, const CategoryLayout& l) {
  return m == Module::locnet ? 3 * l.num_branches() : m == Module::joints ? 3 * l.num_joints() : m == Module::zoom ? 6 : 3;
}

std::vector<std::string> module_output_names(Module m, const CategoryLayout& l) {
  if (m == Module::joints) return l.joint_names;
  if (m == Module::locnet) return l.branch_names();
  if (m == Module::zoom) return {"joint", "child"};
  return {};
}

ImageStack branch_root_heatmaps(const std::vector<Spherical>& joints, const CategoryLayout& layout,
                                const HeatmapOptions& o) {
  ImageStack out(3 * layout.num_branches(), o.rows, o.cols);
  for (int b = 0; b < layout.num_branches(); ++b) {
    std::vector<Spherical> set = {joints[layout.root]};
    for (int j : layout.branches[b].joints) set.push_back(joints[j]);
    put(out, 3 * b, joint_heatmap(set, o));
  }
  return out;
}

NetSample make_net_sample(Module m, const ShapeSource* source, const CategoryLayout& layout, std::uint64_t seed,
                          const SampleOptions& o) {
  Random rng(seed ^ 0x747261696eull);
  const HeatmapOptions maps = sample_heatmaps(o);
  const int hb = maps.rows, wb = maps.cols;
  NetSample s;
  s.input = ImageStack(module_input_channels(m, layout), hb, wb);
  s.target = ImageStack(module_output_channels(m, layout), hb, wb);
  if (m == Module::eraser) {
    const int k = int(rng.index(9));  // 0..8 points; none: all-zero in, all-zero out
    std::vector<Spherical> pts;
    for (int i = 0; i < k; ++i) pts.push_back(random_ball_point(rng));
    if (k == 0) return s;
    const int pick = int(rng.index(k));
    std::vector<Spherical> rest = pts;
    rest.erase(rest.begin() + pick);
    put(s.input, 0, noisy_heatmap({pts[pick]}, o, rng));
    put(s.input, 3, noisy_heatmap(pts, o, rng));
    put(s.target, 0, joint_heatmap(rest, maps));
    return s;
  }
  SUPPLE_CHECK(source != nullptr, "make_net_sample: this module needs a shape source");
  const CanonicalSurface surface = canonical_surface(*source, seed, o, rng);
  if (m == Module::zoom) {
    const std::vector<ZoomGroup> groups = zoom_groups(layout.category);
    SUPPLE_CHECK(!groups.empty(), std::string("make_net_sample: the ") + category_name(layout.category) + " layout has no zoom groups");
    const ZoomGroup& g = groups[rng.index(groups.size())];
    Vec3 centre = surface.joints[std::size_t(layout.joint(g.joint))];
    for (int k = 0; k < 3; ++k) centre[k] += rng.normal() * o.zoom_jitter;
    const ZoomView view = zoom_view(surface.mesh, centre, o.zoom_radius);
    put(s.input, 0, sample_profile(view.mesh, o, seed, rng));
    for (const std::string& name : {g.joint, g.child})
      s.joints.push_back(to_spherical(view.to_view(surface.joints[std::size_t(layout.joint(name))])));
    s.joints[1].rho = std::min(s.joints[1].rho, kZoomChildReach);
    for (int k = 0; k < 2; ++k) put(s.target, 3 * k, joint_heatmap({s.joints[std::size_t(k)]}, maps));
    return s;
  }
  const ImageStack profile = sample_profile(surface.mesh, o, seed, rng);
  std::vector<Spherical> J;
  for (const Vec3& p : surface.joints) J.push_back(to_spherical(p));
  if (m == Module::joints) {
    put(s.input, 0, profile);
    for (int j = 0; j < layout.num_joints(); ++j) put(s.target, 3 * j, joint_heatmap({J[j]}, maps));
    s.joints = J;
    return s;
  }
  if (m == Module::locnet) {
    put(s.input, 0, profile);
    s.target = branch_root_heatmaps(J, layout, maps);
    s.joint = J[layout.root];
    s.has_joint = true;
    for (const Branch& b : layout.branches) s.branch_joint_counts.push_back(int(b.joints.size()));
    return s;
  }
  const int b = int(rng.index(layout.num_branches()));
  const Branch& br = layout.branches[b];
  if (m == Module::filter) {
    // step k: previous joint (root for k = 0), the branch joints not yet found, the next one;
    // k = J_b gives the all-zero case (nothing left)
    const int jb = int(br.joints.size());
    const int k = int(rng.index(jb + 1));
    const Spherical prev = k == 0 ? J[layout.root] : J[br.joints[k - 1]];
    std::vector<Spherical> remaining;
    for (int q = k; q < jb; ++q) remaining.push_back(J[br.joints[q]]);
    put(s.input, 0, noisy_heatmap({prev}, o, rng));
    put(s.input, 3, noisy_heatmap(remaining, o, rng));
    put(s.input, 6, profile);
    if (k < jb) {
      put(s.target, 0, joint_heatmap({J[br.joints[k]]}, maps));
      s.joint = J[br.joints[k]];
      s.has_joint = true;
    }
    return s;
  }
  // mounter: branch b's map plus the profile, then the other branches in order
  const ImageStack all = branch_root_heatmaps(J, layout, maps);
  std::vector<Spherical> mine = {J[layout.root]};
  for (int j : br.joints) mine.push_back(J[j]);
  ImageStack own = noisy_heatmap(mine, o, rng);
  for (std::size_t p = 0; p < own.data.size(); ++p) own.data[p] += profile.data[p];
  put(s.input, 0, own);
  int slot = 1;
  for (int d = 0; d < layout.num_branches(); ++d) {
    if (d == b) continue;
    ImageStack other(3, hb, wb);
    std::copy_n(all.data.begin() + std::size_t(3 * d) * hb * wb, other.data.size(), other.data.begin());
    put(s.input, 3 * slot++, other);
  }
  put(s.target, 0, joint_heatmap({J[br.junction]}, maps));
  s.joint = J[br.junction];
  s.has_joint = true;
  return s;
}

}  // namespace supple
