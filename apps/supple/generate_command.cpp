// supple generate --category C --count N --seed S -o DIR: articulated shapes with exact skeletons.
#include <iomanip>
#include <optional>
#include <iostream>
#include <sstream>

#include "commands.h"
#include "core/errors.h"
#include "io/atomic_output.h"
#include "io/ply_writer.h"
#include "io/png_writer.h"
#include "io/skeleton_json.h"
#include "progress_bar.h"
#include "synth/human_generator.h"
#include "synth/mesh_augment.h"
#include "synth/quadruped_generator.h"
#include "visual/mesh_render.h"

namespace supple::cli {

namespace {
struct GenerateArgs {
  std::string category = "body", out_dir, sheet, makehuman = "../shared/makehuman", augment;
  std::size_t count = 10;
  std::uint64_t seed = 1;
  double pose_strength = 1.0;
  bool quiet = false;
};

/// Seed of the i-th shape of a run (splitmix64 of seed and index).
std::uint64_t shape_seed(std::uint64_t seed, std::size_t i) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + i + 1;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

void run_generate(const GenerateArgs& a) {
  const Category category = parse_category(a.category);
  std::optional<MakeHumanModel> model;
  std::optional<HumanGenerator> humans;
  if (category != Category::quadruped) {
    if (!std::filesystem::exists(std::filesystem::path(a.makehuman) / "base.obj"))
      throw InputError(a.makehuman, "MakeHuman data not found (set --makehuman DIR)");
    model = MakeHumanModel::load(a.makehuman);
    HumanGeneratorOptions go;
    go.pose_strength = a.pose_strength;
    humans.emplace(*model, go);
  }
  const AugmentOptions aug = parse_augment_options(a.augment);
  QuadrupedGeneratorOptions qo;
  qo.pose_strength = a.pose_strength;
  const CategoryLayout layout = category_layout(category);
  std::vector<int> branch_of(layout.num_joints(), -1);
  for (int b = 0; b < layout.num_branches(); ++b)
    for (int j : layout.branches[b].joints) branch_of[j] = b;

  const std::filesystem::path dir(a.out_dir);
  ProgressBar bar("generate " + a.category, a.count, !a.quiet);
  std::vector<RgbImage> thumbs;
  for (std::size_t i = 0; i < a.count; ++i) {
    const std::uint64_t s = shape_seed(a.seed, i);
    GeneratedShape shape = category == Category::body ? humans->body(s)
                                 : category == Category::hand ? humans->hand(s)
                                                              : generate_quadruped(s, qo);
    augment_shape(shape.mesh, shape.skeleton, aug, s);
    std::ostringstream id;
    id << a.category << "_" << std::setw(6) << std::setfill('0') << i;
    AtomicOutput out;
    out.add(dir / (id.str() + ".ply"), encode_ply_mesh(shape.mesh));
    out.add(dir / (id.str() + ".json"), encode_skeleton_json(shape.skeleton));
    out.commit();
    if (!a.sheet.empty() && thumbs.size() < 24) {
      RenderOptions ro;
      ro.size = 200;
      thumbs.push_back(render_shape(shape.mesh, shape.skeleton, branch_of, front_view(), ro));
      thumbs.push_back(render_shape(shape.mesh, shape.skeleton, branch_of, side_view(), ro));
    }
    bar.update(i + 1);
  }
  if (!a.sheet.empty() && !thumbs.empty()) write_file_atomic(a.sheet, encode_png(contact_sheet(thumbs, 8)));
}
}  // namespace

void add_generate_command(CLI::App& app) {
  auto args = std::make_shared<GenerateArgs>();
  CLI::App* cmd = app.add_subcommand("generate", "articulated shapes with exact skeletons (<id>.ply + <id>.json)");
  cmd->add_option("--category", args->category, "body | hand | quadruped")->required();
  cmd->add_option("--count", args->count, "number of shapes")->check(CLI::Range(std::size_t(1), std::size_t(10000000)));
  cmd->add_option("--seed", args->seed, "run seed: the same seed and options give identical files");
  cmd->add_option("-o,--output", args->out_dir, "output directory")->required();
  cmd->add_option("--sheet", args->sheet, "contact sheet PNG of the first shapes (front and side views)");
  cmd->add_option("--makehuman", args->makehuman, "MakeHuman data directory");
  cmd->add_option("--pose-strength", args->pose_strength, "scale of joint ranges (0: rest pose)")->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--augment", args->augment,
                  "surface augmentations, e.g. subdivide=1,decimate=0.01,normal_offset=0.002,delete_vertices=0.05,"
                  "holes=0.1,extra_components=3,partial_scan,rigid");
  cmd->add_flag("-q,--quiet", args->quiet, "no progress bar");
  cmd->callback([args] { run_generate(*args); });
}

}  // namespace supple::cli
