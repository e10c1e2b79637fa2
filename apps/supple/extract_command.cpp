// supple extract INPUT --category C -o OUT.json [--glb OUT.glb] [--bvh OUT.bvh] [--rig OUT.txt]
//                [--png DIR] [--render OUT.png] [--models DIR]
#include <torch/torch.h>

#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "io/atomic_output.h"
#include "io/mesh_reader.h"
#include "io/png_writer.h"
#include "rig_outputs.h"
#include "nn/torch_networks.h"
#include "skeleton/extract_pipeline.h"
#include "visual/profile_picture.h"

namespace supple::cli {

namespace {
struct ExtractArgs {
  std::string input, category, output, png, models = "models", counts = "layout";
  RigOutputArgs outputs;
};

/// DIR/profile.png (the networks' input), DIR/heatmaps.png (one row per branch: LocNet's map
/// of the root and that branch, then their sum), DIR/skeleton.png (the skeleton on the profile).
void add_pictures(AtomicOutput& out, const std::filesystem::path& dir, const ExtractResult& r) {
  PictureOptions po;
  po.scale = 2;
  out.add(dir / "profile.png", encode_png(render_channels(r.profile, po)));
  const ImageStack& maps = r.trace.branch_maps;
  std::vector<RgbImage> rows;
  ImageStack sum(3, maps.rows, maps.cols);
  for (int b = 0; b < maps.channels / 3; ++b) {
    const ImageStack one = channel_group(maps, b);
    for (std::size_t p = 0; p < sum.data.size(); ++p) sum.data[p] += one.data[p];
    rows.push_back(render_channels(one, po));
  }
  for (float& v : sum.data) v = std::min(v, 1.0f);
  rows.push_back(render_channels(sum, po));
  out.add(dir / "heatmaps.png", encode_png(contact_sheet(rows, 1)));
  out.add(dir / "skeleton.png", encode_png(render_profile_with_skeleton(r.profile, r.canonical, r.trace.branch_of_joint, po)));
}

void run_extract(const ExtractArgs& a) {
  using clock = std::chrono::steady_clock;
  const auto ms = [](auto d) { return std::chrono::duration<double, std::milli>(d).count(); };
  const Category category = parse_category(a.category);
  AssemblyOptions assembly;
  assembly.counts = parse_joint_count_rule(a.counts);
  const CategoryLayout layout = category_layout(category);
  torch::set_num_threads(2);
  nn::TorchAssemblyNetworks nets(std::filesystem::path(a.models) / a.category, std::filesystem::path(a.models) / "eraser", layout);

  const auto t0 = clock::now();
  const Mesh mesh = read_mesh(a.input);
  const double load_ms = ms(clock::now() - t0);
  const ExtractResult r = extract_skeleton(mesh, layout, nets, assembly);
  const Skeleton& s = r.skeleton;

  nlohmann::json j = {{"category", a.category}, {"input", a.input}, {"joints", nlohmann::json::array()}};
  for (const Joint& jt : s.joints)
    j["joints"].push_back({{"name", jt.name}, {"parent", jt.parent}, {"pos", {jt.pos.x(), jt.pos.y(), jt.pos.z()}},
                           {"confidence", jt.confidence}});
  j["timing_ms"] = {{"load", load_ms}, {"convert", r.convert_ms}, {"embed", r.embed_ms}};
  AtomicOutput out;
  const double skin_ms = stage_rig_outputs(out, a.outputs, mesh, s, r.trace.branch_of_joint);
  if (skin_ms > 0) j["timing_ms"]["skin"] = skin_ms;
  if (!a.png.empty()) add_pictures(out, a.png, r);
  out.add(a.output, j.dump(2) + "\n");
  out.commit();
  std::cout << a.input << ": " << s.joints.size() << " joints -> " << a.output << " (load " << load_ms << " ms, convert "
            << r.convert_ms << " ms, embed " << r.embed_ms << " ms)\n";
}
}  // namespace

void add_extract_command(CLI::App& app) {
  auto a = std::make_shared<ExtractArgs>();
  CLI::App* cmd = app.add_subcommand("extract", "mesh -> animation skeleton (JSON; GLB, BVH, RigNet text, pictures)");
  cmd->add_option("input", a->input, "mesh file")->required();
  cmd->add_option("--category", a->category, "body | hand | quadruped")->required();
  cmd->add_option("-o,--output", a->output, "skeleton JSON")->required();
  add_rig_output_options(cmd, a->outputs);
  cmd->add_option("--png", a->png, "directory for pictures: profile.png, heatmaps.png, skeleton.png");
  cmd->add_option("--joint-counts", a->counts, "joints per branch: layout (the category's) | peaks (LocNet's, adaptive)");
  cmd->add_option("--models", a->models, "model directory (<category>/ and eraser/ below it)");
  cmd->callback([a] { run_extract(*a); });
}

}  // namespace supple::cli
