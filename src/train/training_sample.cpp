#include "train/training_sample.h"

#include <Eigen/Geometry>
#include <algorithm>

#include "core/random.h"
#include "geometry/canonical_frame.h"
#include "profile/profile_noise.h"
#include "profile/spherical_profile.h"
#include "synth/mesh_augment.h"

namespace supple {

ImageStack branch_root_heatmaps(const std::vector<Spherical>& joints, const CategoryLayout& layout,
                                const HeatmapOptions& o) {
  ImageStack out(3 * layout.num_branches(), o.rows, o.cols);
  for (int b = 0; b < layout.num_branches(); ++b) {
    std::vector<Spherical> set = {joints[layout.root]};
    for (int j : layout.branches[b].joints) set.push_back(joints[j]);
    const ImageStack h = joint_heatmap(set, o);
    std::copy(h.data.begin(), h.data.end(), out.data.begin() + std::size_t(3 * b) * o.rows * o.cols);
  }
  return out;
}

TrainingSample make_training_sample(const ShapeSource& source, const CategoryLayout& layout, std::uint64_t seed,
                                    const SampleOptions& o) {
  Random rng(seed ^ 0x747261696eull);
  GeneratedShape shape = source(seed);
  if (o.augment) {
    AugmentOptions a;
    const double r = rng.uniform();
    if (r < 0.15) a.holes = rng.uniform(0.02, 0.12);
    else if (r < 0.3) a.normal_offset = rng.uniform(0.0005, 0.003);
    else if (r < 0.4) a.partial_scan = true;
    else if (r < 0.5) a.extra_components = int(rng.index(4)) + 1;
    else if (r < 0.6) a.delete_vertices = rng.uniform(0.02, 0.1);
    augment_shape(shape.mesh, shape.skeleton, a, seed);
  }
  const CanonicalFrame frame = estimate_canonical_frame(shape.mesh);
  const Vec3 axis = Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
  const Mat3 jitter = Eigen::AngleAxisd(rng.uniform(0, o.frame_jitter_deg) * M_PI / 180, axis).toRotationMatrix();
  Mesh canonical = to_canonical(shape.mesh, frame);
  for (Vec3& v : canonical.vertices) v = jitter * v;

  TrainingSample s;
  ProfileOptions po;
  po.rows = po.cols = o.profile_size;
  s.profile = convert_to_profile(canonical, po);
  if (o.augment && rng.uniform() < 0.3) {
    ProfileNoiseOptions n;
    n.gaussian = rng.uniform(0, 0.01);
    n.salt_pepper = rng.uniform(0, 0.01);
    add_profile_noise(s.profile, n, seed);
  }
  for (const Joint& j : shape.skeleton.joints) s.joints.push_back(to_spherical(jitter * frame.to_canonical(j.pos)));
  s.branch_heatmaps = branch_root_heatmaps(s.joints, layout, o.heatmap);
  return s;
}

}  // namespace supple
