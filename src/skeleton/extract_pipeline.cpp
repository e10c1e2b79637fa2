#include "skeleton/extract_pipeline.h"

#include <chrono>
#include <optional>
#include <string>

#include "core/errors.h"
#include "geometry/point_surface.h"
#include "profile/image_pooling.h"
#include "profile/point_splat.h"
#include "profile/spherical_profile.h"
#include "skeleton/joint_containment.h"
#include "skeleton/mirror_pass.h"

namespace supple {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

/// The canonical surfaces the estimator may test bones against: the shape's and its mirror
/// image's (null for splatted point clouds).
struct Surfaces {
  const SurfaceWinding* shape = nullptr;
  const SurfaceWinding* mirrored = nullptr;
};

/// The networks' part, once r.frame and r.profile are set; `full` is the unpooled profile,
/// `mirrored` the mirror image's (null: no mirror pass) and `outer` holds the standard ray
/// channel (the outer surface the joints are kept under).
void assemble(ExtractResult& r, const ImageStack& full, const ImageStack* mirrored, const ImageStack& outer,
              const Surfaces& surfaces, const SkeletonEstimator& estimate) {
  const auto t1 = Clock::now();
  r.canonical = estimate(r.profile, surfaces.shape, &r.trace);
  if (mirrored) {
    AssemblyTrace unused;
    Skeleton second = estimate(average_pool(*mirrored, full.rows / r.profile.rows), surfaces.mirrored, &unused);
    for (Joint& j : second.joints) j.pos = r.frame.mirror_canonical(j.pos);
    r.canonical = average_with_mirror_pass(r.canonical, second);
  }
  keep_joints_under_outer_surface(r.canonical, outer);
  uncross_mirror_pairs(r.canonical);
  r.skeleton = r.canonical;
  for (Joint& j : r.skeleton.joints) j.pos = r.frame.to_input(j.pos);
  r.embed_ms = ms_since(t1);
}

}  // namespace

PointMethod parse_point_method(const std::string& name) {
  if (name == "splat") return PointMethod::splat;
  if (name == "ball-pivoting") return PointMethod::ball_pivoting;
  throw InvalidArgument("unknown point method '" + name + "' (expected splat or ball-pivoting)");
}

ExtractResult extract_skeleton(const PointCloud& cloud, PointMethod method, const SkeletonEstimator& estimate,
                               const ExtractOptions& options) {
  if (method == PointMethod::ball_pivoting) {
    const auto t0 = Clock::now();
    const Mesh mesh = reconstruct_ball_pivoting(cloud);
    const double rebuild_ms = ms_since(t0);
    ExtractResult r = extract_skeleton(mesh, estimate, options);
    r.convert_ms += rebuild_ms;
    return r;
  }
  if (options.profile != ProfileVariant::standard)
    throw InvalidArgument(std::string("point clouds are splatted into standard SUPPLE images; these networks take the ") +
                          profile_variant_name(options.profile) + " variant");
  const auto t0 = Clock::now();
  ExtractResult r;
  r.frame = estimate_canonical_frame(cloud.points);
  std::vector<Vec3> canonical;
  canonical.reserve(cloud.points.size());
  for (const Vec3& p : cloud.points) canonical.push_back(r.frame.to_canonical(p));
  const ImageStack full = splat_points(canonical);
  r.profile = average_pool(full, 2);
  ImageStack mirrored;
  if (options.mirror_pass) {
    for (Vec3& p : canonical) p = r.frame.mirror_canonical(p);
    mirrored = splat_points(canonical);
  }
  r.convert_ms = ms_since(t0);
  assemble(r, full, options.mirror_pass ? &mirrored : nullptr, full, {}, estimate);
  return r;
}

ExtractResult extract_skeleton(const Mesh& mesh, const SkeletonEstimator& estimate, const ExtractOptions& options) {
  const auto t0 = Clock::now();
  ExtractResult r;
  r.frame = estimate_canonical_frame(mesh);
  r.images = options.profile;
  Mesh canonical = to_canonical(mesh, r.frame);
  ProfileOptions po;
  po.variant = options.profile;
  const ImageStack full = convert_to_profile(canonical, po);
  ImageStack outer;  // when the input images lack the standard ray channel the joints are kept under
  if (po.variant == ProfileVariant::innermost_ray || po.variant == ProfileVariant::cartesian) {
    outer = ImageStack(3, po.rows, po.cols);
    convert_channel(canonical, ProfileChannel::ray, ProfileOptions{}, outer);
  }
  r.profile = average_pool(full, 2);
  const SurfaceWinding shape(canonical);
  std::optional<SurfaceWinding> mirrored_shape;
  ImageStack mirrored;
  if (options.mirror_pass) {
    for (Vec3& v : canonical.vertices) v = r.frame.mirror_canonical(v);
    mirrored = convert_to_profile(canonical, po);
    mirrored_shape.emplace(canonical);
  }
  r.convert_ms = ms_since(t0);
  const Surfaces surfaces{&shape, mirrored_shape ? &*mirrored_shape : nullptr};
  assemble(r, full, options.mirror_pass ? &mirrored : nullptr, outer.data.empty() ? full : outer, surfaces, estimate);
  return r;
}

}  // namespace supple
