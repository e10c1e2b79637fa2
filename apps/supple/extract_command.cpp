// supple extract INPUT --category C -o OUT.json [--rig OUT.txt] [--models DIR]
#include <torch/torch.h>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.h"
#include "io/atomic_output.h"
#include "io/mesh_reader.h"
#include "nn/torch_networks.h"
#include "skeleton/extract_pipeline.h"

namespace supple::cli {

namespace {
struct ExtractArgs {
  std::string input, category, output, rig, models = "models";
};

std::string rignet_text(const Skeleton& s) {
  std::ostringstream out;
  out << std::setprecision(9);
  for (const Joint& j : s.joints) out << "joints " << j.name << " " << j.pos.x() << " " << j.pos.y() << " " << j.pos.z() << "\n";
  for (const Joint& j : s.joints)
    if (j.parent < 0) out << "root " << j.name << "\n";
  for (const Joint& j : s.joints)
    if (j.parent >= 0) out << "hier " << s.joints[j.parent].name << " " << j.name << "\n";
  return out.str();
}

void run_extract(const ExtractArgs& a) {
  using clock = std::chrono::steady_clock;
  const auto ms = [](auto d) { return std::chrono::duration<double, std::milli>(d).count(); };
  const Category category = parse_category(a.category);
  const CategoryLayout layout = category_layout(category);
  torch::set_num_threads(2);
  nn::TorchAssemblyNetworks nets(std::filesystem::path(a.models) / a.category, std::filesystem::path(a.models) / "eraser", layout);

  const auto t0 = clock::now();
  const Mesh mesh = read_mesh(a.input);
  const double load_ms = ms(clock::now() - t0);
  const ExtractResult r = extract_skeleton(mesh, layout, nets);
  const Skeleton& s = r.skeleton;

  nlohmann::json j = {{"category", a.category}, {"input", a.input}, {"joints", nlohmann::json::array()}};
  for (const Joint& jt : s.joints)
    j["joints"].push_back({{"name", jt.name}, {"parent", jt.parent}, {"pos", {jt.pos.x(), jt.pos.y(), jt.pos.z()}},
                           {"confidence", jt.confidence}});
  j["timing_ms"] = {{"load", load_ms}, {"convert", r.convert_ms}, {"embed", r.embed_ms}};
  AtomicOutput out;
  out.add(a.output, j.dump(2) + "\n");
  if (!a.rig.empty()) out.add(a.rig, rignet_text(s));
  out.commit();
  std::cout << a.input << ": " << s.joints.size() << " joints -> " << a.output << " (load " << load_ms << " ms, convert "
            << r.convert_ms << " ms, embed " << r.embed_ms << " ms)\n";
}
}  // namespace

void add_extract_command(CLI::App& app) {
  auto a = std::make_shared<ExtractArgs>();
  CLI::App* cmd = app.add_subcommand("extract", "mesh -> animation skeleton (JSON, optional RigNet text)");
  cmd->add_option("input", a->input, "mesh file")->required();
  cmd->add_option("--category", a->category, "body | hand | quadruped")->required();
  cmd->add_option("-o,--output", a->output, "skeleton JSON")->required();
  cmd->add_option("--rig", a->rig, "RigNet text file (joints, root, hier lines)");
  cmd->add_option("--models", a->models, "model directory (<category>/ and eraser/ below it)");
  cmd->callback([a] { run_extract(*a); });
}

}  // namespace supple::cli
