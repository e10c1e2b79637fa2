// supple generate --category C --count N --seed S -o DIR: articulated shapes with exact skeletons.
#include <iomanip>
#include <iostream>
#include <sstream>

#include "commands.h"
#include "core/errors.h"
#include "io/atomic_output.h"
#include "io/ply_writer.h"
#include "io/png_writer.h"
#include "io/skeleton_json.h"
#include "progress_bar.h"
#include "shape_options.h"
#include "synth/shape_source.h"
#include "geometry/surface_sampling.h"
#include "synth/mesh_augment.h"
#include "visual/mesh_render.h"

namespace supple::cli {

namespace {
struct GenerateArgs {
  std::string category = "body", out_dir, sheet, makehuman = "../shared/makehuman", augment;
  std::size_t count = 10, points = 0;
  std::uint64_t seed = 1;
  ShapeSourceOptions shapes;
  bool quiet = false;
};

void run_generate(const GenerateArgs& a) {
  const Category category = parse_category(a.category);
  const ShapeSource source(category, a.makehuman, a.shapes);
  const AugmentOptions aug = parse_augment_options(a.augment);
  const CategoryLayout layout = category_layout(category);
  std::vector<int> branch_of(layout.num_joints(), -1);
  for (int b = 0; b < layout.num_branches(); ++b)
    for (int j : layout.branches[b].joints) branch_of[j] = b;

  const std::filesystem::path dir(a.out_dir);
  ProgressBar bar("generate " + a.category, a.count, !a.quiet);
  std::vector<RgbImage> thumbs;
  for (std::size_t i = 0; i < a.count; ++i) {
    const std::uint64_t s = ShapeSource::shape_seed(a.seed, i);
    GeneratedShape shape = source(s);
    augment_shape(shape.mesh, shape.skeleton, aug, s);
    std::ostringstream id;
    id << a.category << "_" << std::setw(6) << std::setfill('0') << i;
    AtomicOutput out;
    // as a point cloud: area-uniform samples of the (augmented) surface, like a scanner's
    out.add(dir / (id.str() + ".ply"), a.points ? encode_ply_points(sample_uniform(shape.mesh, a.points, s ^ 0x706f696e7473ull))
                                                : encode_ply_mesh(shape.mesh));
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
  cmd->add_option("--pose-strength", args->shapes.pose_strength, "scale of joint ranges (0: rest pose)")->check(CLI::Range(0.0, 1.0));
  add_shape_share_options(cmd, args->shapes);
  cmd->add_option("--augment", args->augment,
                  "surface augmentations, e.g. subdivide=1,decimate=0.01,normal_offset=0.002,delete_vertices=0.05,"
                  "holes=0.1,extra_components=3,partial_scan,rigid");
  cmd->add_option("--points", args->points, "write each shape as a point cloud of this many surface samples (PLY, no faces)");
  cmd->add_flag("-q,--quiet", args->quiet, "no progress bar");
  cmd->callback([args] { run_generate(*args); });
}

}  // namespace supple::cli
