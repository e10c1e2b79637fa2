#pragma once
// The rigged-asset outputs shared by `extract` and `skin`: --glb, --bvh, --rig, --render.
#include <CLI/CLI.hpp>
#include <chrono>
#include <string>
#include <vector>

#include "io/atomic_output.h"
#include "io/png_writer.h"
#include "io/skinned_export.h"
#include "skinning/skin_weights.h"
#include "visual/mesh_render.h"

namespace supple::cli {

struct RigOutputArgs {
  std::string glb, bvh, rig, render;
};

inline void add_rig_output_options(CLI::App* cmd, RigOutputArgs& a) {
  cmd->add_option("--glb", a.glb, "glTF binary: the mesh skinned to the skeleton (joint names, inverse bind matrices)");
  cmd->add_option("--bvh", a.bvh, "BVH: the hierarchy with offsets, one rest frame");
  cmd->add_option("--rig", a.rig, "RigNet text file (joints, root, hier and skin lines)");
  cmd->add_option("--render", a.render, "PNG: the skeleton over the shaded mesh, front and side");
}

/// Stages the requested outputs (mesh and skeleton in input coordinates); returns the time spent
/// on skin weights in ms (0 when none were needed).
inline double stage_rig_outputs(AtomicOutput& out, const RigOutputArgs& a, const Mesh& mesh, const Skeleton& s,
                                const std::vector<int>& branch_of_joint) {
  double skin_ms = 0;
  if (!a.glb.empty() || !a.rig.empty()) {
    const auto t0 = std::chrono::steady_clock::now();
    const SkinWeights weights = compute_skin_weights(mesh, s);
    skin_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!a.glb.empty()) out.add(a.glb, encode_skinned_glb(mesh, s, weights));
    if (!a.rig.empty()) out.add(a.rig, encode_rignet_rig(s, &weights));
  }
  if (!a.bvh.empty()) out.add(a.bvh, encode_bvh(s));
  if (!a.render.empty()) {
    RenderOptions ro;
    ro.size = 384;
    out.add(a.render, encode_png(contact_sheet({render_shape(mesh, s, branch_of_joint, front_view(), ro),
                                                render_shape(mesh, s, branch_of_joint, side_view(), ro)}, 2)));
  }
  return skin_ms;
}

}  // namespace supple::cli
