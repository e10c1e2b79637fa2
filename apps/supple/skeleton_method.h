#pragma once
// The choice of inference method shared by `extract` and `eval`: --method joints (one pass:
// models/<category>/joints.safetensors) or branches (recurrent: locnet, filter, mounter and the eraser),
// --joint-counts for the recurrent one, --points for point clouds, --models for the directory;
// and the one way both read an input that may be a mesh or a point cloud.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/errors.h"
#include "io/mesh_reader.h"
#include "input_limits.h"
#include "io/point_cloud_reader.h"
#include "nn/torch_networks.h"
#include "skeleton/extract_pipeline.h"
#include "skeleton/joint_map_skeleton.h"

namespace supple::cli {

struct MethodArgs {
  std::string method = "joints", counts = "layout", points = "splat", models = "models";
  bool single_pass = false;  ///< no estimate from the mirror image or from turned views
  std::vector<double> long_axis_turns = ExtractOptions{}.long_axis_turns;  ///< degrees (ExtractOptions::long_axis_turns)
  bool turn_test = true;     ///< also estimate from the half-turned shape (ExtractOptions::turn_test)
  bool stretch_tips = true;  ///< lay collapsed chain ends along the surface (ExtractOptions::stretch_tips)
  bool tail_ends = true;     ///< a tail's last joint at the centre of its round end (ExtractOptions::tail_ends)
  bool centre_limbs = true;  ///< centre limb joints in their cross-sections (ExtractOptions::centre_limbs)
  bool metacarpal_row = true;  ///< a hand's metacarpal bases from its knuckles (ExtractOptions::metacarpal_row)
  bool mirror_symmetry = true;  ///< a symmetric skeleton for a symmetric mesh (ExtractOptions::mirror_symmetry)
  bool bone_offsets = true;  ///< the measured along-bone offsets of the joint maps (ExtractOptions::bone_offsets)
  bool chain_fractions = true;  ///< joints toward their labels' place between their neighbours (ExtractOptions::chain_fractions)
  bool leaf_reach = true;  ///< a body's feet and hands where their labels lie in their bones' reach (ExtractOptions::leaf_reach)
  bool tip_reach = true;  ///< an animal's ear tips toward the ear's tip on the surface (ExtractOptions::tip_reach)
  bool zoom = true;  ///< a body's wrists and hands (a hand's last finger joints) again from closer views, with the model's zoom module (ExtractOptions::zoom)
};

inline void add_method_options(CLI::App* cmd, MethodArgs& a) {
  cmd->add_option("--method", a.method, "joints (one pass, per-joint maps) | branches (recurrent branch assembly)");
  cmd->add_option("--joint-counts", a.counts, "branches: joints per branch from the layout | LocNet's peaks");
  cmd->add_option("--points", a.points, "point clouds (.xyz .pts .pcd, .ply without faces): splat | ball-pivoting");
  cmd->add_option("--models", a.models, "model directory (<category>/ and eraser/ below it)");
  cmd->add_flag("--single-pass", a.single_pass,
                "one estimate: no mirror pass and no turned views (nothing combined with the first estimate)");
  cmd->add_option("--long-axis-turns", a.long_axis_turns,
                  "degrees, comma-separated: also estimate from the shape (and its mirror image) turned about its long axis "
                  "by each, combined joint by joint (default 16,-16)")
      ->delimiter(',')
      ->expected(0, -1)
      ->check(CLI::Range(-180.0, 180.0));
  cmd->add_flag("--turn-test,!--no-turn-test", a.turn_test,
                "also estimate from the shape turned head for tail and keep the more confident (default on)");
  cmd->add_flag("--stretch-tips,!--no-stretch-tips", a.stretch_tips,
                "quadrupeds: lay ears, tail tips and paws the maps collapsed onto their base along the surface (default on)");
  cmd->add_flag("--tail-ends,!--no-tail-ends", a.tail_ends,
                "quadrupeds: move a tail's last joint out to the centre of the tail's round end on the surface (default on)");
  cmd->add_flag("--centre-limbs,!--no-centre-limbs", a.centre_limbs,
                "meshes: move limb joints (knees, elbows, wrists, fingers, legs, tails) to the centres of their cross-sections, bent ones on toward the outside of the bend as rigs place them (default on)");
  cmd->add_flag("--metacarpal-row,!--no-metacarpal-row", a.metacarpal_row,
                "hands: lay the four metacarpal bases as the row the wrist and knuckles give (default on)");
  cmd->add_flag("--mirror-symmetry,!--no-mirror-symmetry", a.mirror_symmetry,
                "meshes of bodies: a mirror-symmetric skeleton when the surface is its own mirror image, as in a bind pose (default on)");
  cmd->add_flag("--bone-offsets,!--no-bone-offsets", a.bone_offsets,
                "move the joints the shipped models place steadily off (an animal's ear bases, ears' middle joints and head, a body's feet and wrists) back, along their bones or apart from their mirror partners, by the offsets measured on training-seed shapes (default on)");
  cmd->add_flag("--chain-fractions,!--no-chain-fractions", a.chain_fractions,
                "move the joints whose place between their parent and child the labels fix tightly (a body's wrists, collars and spine2, an animal's ears' middle joints) most of the way there (default on)");
  cmd->add_flag("--leaf-reach,!--no-leaf-reach", a.leaf_reach,
                "bodies: place the feet and hands along their bones at the measured fraction of the way to the toes' and fingers' tips on the surface (default on)");
  cmd->add_flag("--tip-reach,!--no-tip-reach", a.tip_reach,
                "quadrupeds: place the ear tips on the ray from the ear's base to its tip on the surface, at the measured fraction of the way (default on)");
  cmd->add_flag("--zoom,!--no-zoom", a.zoom,
                "meshes: place a body's wrists and hands (a hand's last finger joints) again from closer views of the surface about them, where the model directory has a zoom module (default on)");
}

/// A mesh, or a point cloud when the file is one (io/point_cloud_reader.h).
struct ShapeInput {
  bool points = false;
  Mesh mesh;
  PointCloud cloud;
};

inline ShapeInput read_shape_input(const std::filesystem::path& path, const InputLimits& limits) {
  ShapeInput in;
  in.points = is_point_cloud_file(path);
  if (in.points) in.cloud = read_point_cloud(path, limits.points());
  else in.mesh = read_mesh(path, limits.mesh());
  return in;
}

/// Loaded networks: the estimator that owns them and the input images they take.
struct Estimator {
  SkeletonEstimator estimate;
  ProfileVariant profile = ProfileVariant::standard;
  double view_bone_weight = kViewBoneWeight;  ///< ExtractOptions::view_bone_weight for this method
  ZoomModel zoom;  ///< ExtractOptions::zoom: the category's zoom module, when used and present
};

/// The skeleton of either kind of input; point clouds by the method of --points.
inline ExtractResult extract_skeleton(const ShapeInput& in, const MethodArgs& a, const Estimator& e) {
  ExtractOptions o;
  o.mirror_pass = !a.single_pass;
  o.long_axis_turns = a.single_pass ? std::vector<double>{} : a.long_axis_turns;
  o.turn_test = a.turn_test;
  o.stretch_tips = a.stretch_tips;
  o.tail_ends = a.tail_ends;
  o.centre_limbs = a.centre_limbs;
  o.metacarpal_row = a.metacarpal_row;
  o.bone_offsets = a.bone_offsets;
  o.chain_fractions = a.chain_fractions;
  o.leaf_reach = a.leaf_reach;
  o.tip_reach = a.tip_reach;
  o.mirror_symmetry = a.mirror_symmetry;
  o.profile = e.profile;
  o.view_bone_weight = e.view_bone_weight;
  o.zoom = e.zoom;
  return in.points ? extract_skeleton(in.cloud, parse_point_method(a.points), e.estimate, o)
                   : extract_skeleton(in.mesh, e.estimate, o);
}

/// Loads the chosen networks (InputError for a missing model file).
inline Estimator load_estimator(const MethodArgs& a, const CategoryLayout& layout) {
  const std::filesystem::path dir = std::filesystem::path(a.models) / category_name(layout.category);
  if (a.method == "joints") {
    auto net = std::make_shared<nn::TorchJointNetwork>(dir, layout);
    const HeatmapFrame frame = heatmap_frame(net->profile_variant());
    Estimator e{[net, layout, frame](const ImageStack& profile, const SurfaceWinding* shape, AssemblyTrace* trace) {
                  return skeleton_from_joint_maps(net->joint_maps(profile), layout, trace, {frame, shape});
                },
                net->profile_variant(), kViewBoneWeight, {}};
    if (a.zoom && !zoom_groups(layout.category).empty() && std::filesystem::exists(dir / "zoom.safetensors")) {
      auto zoom = std::make_shared<nn::TorchZoomNetwork>(dir);
      e.zoom = {zoom->view(), [zoom](const std::vector<ImageStack>& images) { return zoom->maps(images); }};
    }
    return e;
  }
  if (a.method != "branches") throw InvalidArgument("unknown method '" + a.method + "' (expected joints or branches)");
  AssemblyOptions options;
  options.counts = parse_joint_count_rule(a.counts);
  auto nets = std::make_shared<nn::TorchAssemblyNetworks>(dir, std::filesystem::path(a.models) / "eraser", layout);
  options.frame = heatmap_frame(nets->profile_variant());
  return {[nets, layout, options](const ImageStack& profile, const SurfaceWinding*, AssemblyTrace* trace) {
            return assemble_skeleton(profile, layout, *nets, options, trace);
          },
          nets->profile_variant(), 0.0, {}};
}

}  // namespace supple::cli
