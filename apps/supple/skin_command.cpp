// supple skin INPUT --skeleton SKELETON.json [--glb OUT.glb] [--bvh OUT.bvh] [--rig OUT.txt] [--render OUT.png]
// Binds a given skeleton (same JSON schema as extract's output and the ground truth) to a mesh.
#include <iostream>

#include "commands.h"
#include "core/errors.h"
#include "input_limits.h"
#include "io/mesh_reader.h"
#include "io/skeleton_json.h"
#include "rig_outputs.h"

namespace supple::cli {

namespace {
struct SkinArgs {
  std::string input, skeleton;
  RigOutputArgs outputs;
  InputLimits limits;
};

/// Colour groups for a picture: the root's child subtree each joint belongs to (-1: the root).
std::vector<int> subtree_of_root_child(const Skeleton& s) {
  std::vector<int> group(s.joints.size(), -1);
  int next = 0;
  for (std::size_t j = 0; j < s.joints.size(); ++j) {
    int a = int(j), steps = 0;
    while (a >= 0 && s.joints[a].parent >= 0 && s.joints[s.joints[a].parent].parent >= 0 && steps++ <= int(s.joints.size()))
      a = s.joints[a].parent;
    if (s.joints[j].parent < 0) continue;
    if (group[a] < 0) group[a] = next++;
    group[j] = group[a];
  }
  return group;
}

void run_skin(const SkinArgs& a) {
  const RigOutputArgs& o = a.outputs;
  if (o.glb.empty() && o.bvh.empty() && o.rig.empty() && o.render.empty())
    throw InvalidArgument("skin: name at least one output (--glb, --bvh, --rig, --render)");
  const Mesh mesh = read_mesh(a.input, a.limits.mesh());
  const Skeleton s = read_skeleton_json(a.skeleton);
  AtomicOutput out;
  const double skin_ms = stage_rig_outputs(out, o, mesh, s, subtree_of_root_child(s));
  out.commit();
  std::cout << a.input << ": " << s.joints.size() << " joints bound to " << mesh.num_vertices() << " vertices";
  if (skin_ms > 0) std::cout << " (skin weights " << skin_ms << " ms)";
  std::cout << "\n";
}
}  // namespace

void add_skin_command(CLI::App& app) {
  auto a = std::make_shared<SkinArgs>();
  CLI::App* cmd = app.add_subcommand("skin", "bind a given skeleton to a mesh: skin weights, GLB, BVH, RigNet text, render");
  cmd->add_option("input", a->input, "mesh file")->required();
  cmd->add_option("--skeleton", a->skeleton, "skeleton JSON (joints: name, parent, pos in the mesh's coordinates)")->required();
  add_rig_output_options(cmd, a->outputs);
  add_input_limit_options(cmd, a->limits);
  cmd->callback([a] { run_skin(*a); });
}

}  // namespace supple::cli
