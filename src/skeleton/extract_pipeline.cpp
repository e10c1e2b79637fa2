#include "skeleton/extract_pipeline.h"

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include <tbb/parallel_for.h>

#include "core/errors.h"
#include "geometry/mirror_plane.h"
#include "geometry/point_surface.h"
#include "profile/image_pooling.h"
#include "profile/point_splat.h"
#include "profile/spherical_profile.h"
#include "skeleton/anatomical_sides.h"
#include "skeleton/bone_offsets.h"
#include "skeleton/chain_fractions.h"
#include "skeleton/collapsed_tips.h"
#include "skeleton/joint_containment.h"
#include "skeleton/limb_centring.h"
#include "skeleton/metacarpal_row.h"
#include "skeleton/view_combination.h"
#include "skeleton/mirror_symmetry.h"

namespace supple {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

/// How one view of the shape becomes images: a mesh converts exactly (and gives a surface for
/// the inside tests), a point cloud is splatted (no surface).
struct ViewSource {
  const Mesh* mesh = nullptr;                 ///< canonical mesh, or null
  const std::vector<Vec3>* points = nullptr;  ///< canonical points when there is no mesh
  ProfileOptions options;
};

/// One view's networks' input and surface.
struct View {
  /// An orthogonal map of the canonical frame (the identity, the mirror reflection, the half
  /// turn, turns about the long axis, and their products): the view is the shape seen through
  /// it, and joints estimated on the view come back by its transpose.
  Mat3 map = Mat3::Identity();
  ImageStack full;                      ///< unpooled profile [3, Ha, Wa]
  std::optional<SurfaceWinding> shape;  ///< canonical surface of the view (meshes only)
};

View make_view(const ViewSource& src, const Mat3& map) {
  View v;
  v.map = map;
  const bool identity = map == Mat3::Identity();
  if (src.mesh) {
    Mesh moved;  // the mapped mesh (the identity view converts the canonical mesh itself)
    if (!identity) {
      moved = *src.mesh;
      for (Vec3& p : moved.vertices) p = map * p;
    }
    const Mesh& m = identity ? *src.mesh : moved;
    v.full = convert_to_profile(m, src.options);
    v.shape.emplace(m);
  } else {
    std::vector<Vec3> pts = *src.points;
    for (Vec3& p : pts) p = map * p;
    v.full = splat_points(pts);
  }
  return v;
}

/// The estimate from one view, in the frame's canonical coordinates.
Skeleton estimate_view(const View& v, int pool, const SkeletonEstimator& estimate, AssemblyTrace* trace) {
  Skeleton s = estimate(average_pool(v.full, pool), v.shape ? &*v.shape : nullptr, trace);
  for (Joint& j : s.joints) j.pos = v.map.transpose() * j.pos;
  return s;
}

/// Views of the shape and their estimates (canonical coordinates), one per map.
struct ViewEstimates {
  std::vector<View> views;
  std::vector<Skeleton> skeletons;
  std::vector<AssemblyTrace> traces;
};

/// The views through `maps` and their estimates, each view on a thread of its own: all
/// conversions (timed into convert_ms), then all estimates (embed_ms), with their traces when
/// `traced` (none otherwise: the estimators skip them). The networks run single-threaded, so no
/// estimate depends on how many run at once.
ViewEstimates estimate_views(const ViewSource& src, const std::vector<Mat3>& maps, bool traced, int pool,
                             const SkeletonEstimator& estimate, double& convert_ms, double& embed_ms) {
  ViewEstimates out;
  const std::size_t n = maps.size();
  out.views.resize(n);
  out.skeletons.resize(n);
  if (traced) out.traces.resize(n);
  auto t = Clock::now();
  tbb::parallel_for(std::size_t(0), n, std::size_t(1), [&](std::size_t i) { out.views[i] = make_view(src, maps[i]); });
  convert_ms += ms_since(t);
  t = Clock::now();
  tbb::parallel_for(std::size_t(0), n, std::size_t(1),
                    [&](std::size_t i) { out.skeletons[i] = estimate_view(out.views[i], pool, estimate, traced ? &out.traces[i] : nullptr); });
  embed_ms += ms_since(t);
  return out;
}

double mean_confidence(const Skeleton& s) {
  double sum = 0;
  for (const Joint& j : s.joints) sum += j.confidence;
  return s.joints.empty() ? 0 : sum / double(s.joints.size());
}

/// Everything after the canonical frame: the first view (and the half-turned one, keeping the
/// more confident), the mirror pass and the views turned about the long axis, combined, the
/// joints kept under the outer surface (`outer`'s standard ray channel; null: the chosen view's
/// own), uncrossed and mapped back. `convert_ms` so far is
/// in r; the later conversions count there too.
void estimate_skeleton(ExtractResult& r, const ViewSource& src, const ImageStack* outer, const SkeletonEstimator& estimate,
                       const ExtractOptions& options) {
  double convert_ms = 0, embed_ms = 0;
  const int pool = 2;
  std::vector<Mat3> first = {Mat3::Identity()};
  if (options.turn_test) first.push_back(r.frame.half_turn());
  ViewEstimates a = estimate_views(src, first, true, pool, estimate, convert_ms, embed_ms);
  const std::size_t k = a.skeletons.size() > 1 && mean_confidence(a.skeletons[1]) > mean_confidence(a.skeletons[0]);
  View chosen = std::move(a.views[k]);
  r.canonical = std::move(a.skeletons[k]);
  r.trace = std::move(a.traces[k]);
  r.view = chosen.map;
  r.profile = average_pool(chosen.full, pool);
  // the chosen view turned, and its mirror image and that turned
  std::vector<Mat3> more;
  const Mat3 mirror = r.frame.mirror_reflection() * chosen.map;
  if (options.mirror_pass) more.push_back(mirror);
  for (double degrees : options.long_axis_turns) {
    const Mat3 turn = r.frame.long_axis_turn(degrees * M_PI / 180);
    more.push_back(turn * chosen.map);
    if (options.mirror_pass) more.push_back(turn * mirror);
  }
  if (!more.empty()) {
    ViewEstimates b = estimate_views(src, more, false, pool, estimate, convert_ms, embed_ms);
    const auto t = Clock::now();
    b.skeletons.insert(b.skeletons.begin(), r.canonical);
    ViewCombineOptions combine;
    combine.bone_weight = options.view_bone_weight;
    r.canonical = combine_view_estimates(b.skeletons, combine);
    embed_ms += ms_since(t);
  }
  const auto t = Clock::now();
  if (options.metacarpal_row) lay_metacarpal_row(r.canonical);
  // the bound needs a surface: a splatted cloud has no inside test, and open or partial clouds
  // lost more to it than closed ones gained (skeleton/joint_containment.h)
  if (chosen.shape) {
    ContainmentOptions containment;
    containment.shape = &*chosen.shape;
    if (outer) {
      containment.shape_map = chosen.map;
      keep_joints_under_outer_surface(r.canonical, *outer, containment);
    } else {
      // the chosen view's ray channel, in its own coordinates
      for (Joint& j : r.canonical.joints) j.pos = chosen.map * j.pos;
      keep_joints_under_outer_surface(r.canonical, chosen.full, containment);
      for (Joint& j : r.canonical.joints) j.pos = chosen.map * j.pos;
    }
  }
  uncross_mirror_pairs(r.canonical);
  const std::vector<Vec3>& surface = src.mesh ? src.mesh->vertices : *src.points;
  if (options.tail_ends) reach_tail_end(r.canonical, surface);
  // the cross-sections need a surface: a splatted cloud has none
  if (options.centre_limbs && src.mesh) centre_joints_in_limbs(r.canonical, *src.mesh);
  if (options.stretch_tips && stretches_collapsed_tips(r.canonical.category)) stretch_collapsed_tips(r.canonical, surface);
  if (options.mirror_symmetry && src.mesh && r.canonical.category == "body")
    if (const std::optional<MirrorPlane> plane = symmetry_plane(*src.mesh)) symmetrize_skeleton(r.canonical, *plane);
  if (options.bone_offsets) apply_bone_offsets(r.canonical, measured_bone_offsets(r.canonical.category));
  if (options.chain_fractions) place_at_chain_fractions(r.canonical, measured_chain_fractions(r.canonical.category));
  if (options.leaf_reach) place_leaves_by_reach(r.canonical, surface, measured_leaf_reaches(r.canonical.category));
  if (options.tip_reach) place_at_tip_reach(r.canonical, surface, measured_tip_reaches(r.canonical.category));
  if (src.mesh) refine_in_zoom_views(r.canonical, *src.mesh, options.zoom, options.zoom_refine);
  name_sides_anatomically(r.canonical, surface);
  r.skeleton = r.canonical;
  for (Joint& j : r.skeleton.joints) j.pos = r.frame.to_input(j.pos);
  r.convert_ms += convert_ms;
  r.embed_ms = embed_ms + ms_since(t);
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
  r.convert_ms = ms_since(t0);
  ViewSource src;
  src.points = &canonical;
  estimate_skeleton(r, src, nullptr, estimate, options);
  return r;
}

ExtractResult extract_skeleton(const Mesh& mesh, const SkeletonEstimator& estimate, const ExtractOptions& options) {
  const auto t0 = Clock::now();
  ExtractResult r;
  r.frame = estimate_canonical_frame(mesh);
  r.images = options.profile;
  const Mesh canonical = to_canonical(mesh, r.frame);
  ViewSource src;
  src.mesh = &canonical;
  src.options.variant = options.profile;
  // when the input images lack the standard ray channel, the joints are kept under the
  // standard one of the shape itself
  std::optional<ImageStack> outer;
  if (options.profile == ProfileVariant::innermost_ray || options.profile == ProfileVariant::cartesian) {
    outer.emplace(3, src.options.rows, src.options.cols);
    convert_channel(canonical, ProfileChannel::ray, ProfileOptions{}, *outer);
  }
  r.convert_ms = ms_since(t0);
  estimate_skeleton(r, src, outer ? &*outer : nullptr, estimate, options);
  return r;
}

}  // namespace supple
