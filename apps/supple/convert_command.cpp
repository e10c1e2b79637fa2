// supple convert INPUT -o DIR: the SUPPLE image of a mesh, its picture, inverse points, frame.
#include <chrono>
#include <iostream>

#include "commands.h"
#include "input_limits.h"
#include "frame_json.h"
#include "geometry/canonical_frame.h"
#include "io/atomic_output.h"
#include "io/mesh_reader.h"
#include "io/npy_format.h"
#include "io/ply_writer.h"
#include "io/png_writer.h"
#include "profile/profile_inverse.h"
#include "profile/spherical_profile.h"
#include "visual/profile_picture.h"

namespace supple::cli {

namespace {
struct ConvertArgs {
  std::string input, out_dir;
  int size = 256;
  bool no_align = false;
  InputLimits limits;
};

void run_convert(const ConvertArgs& a) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const Mesh mesh = read_mesh(a.input, a.limits.mesh());
  const auto t1 = clock::now();
  CanonicalOptions co;
  co.alignment = a.no_align ? Alignment::none : Alignment::lambda;
  const CanonicalFrame frame = estimate_canonical_frame(mesh, co);
  const Mesh canonical = to_canonical(mesh, frame);
  ProfileOptions po;
  po.rows = po.cols = a.size;
  const ImageStack profile = convert_to_profile(canonical, po);
  const auto t2 = clock::now();

  std::vector<Vec3> points = profile_points(profile);
  for (Vec3& p : points) p = frame.to_input(p);
  nlohmann::json transform = frame_json(frame);
  transform["profile"] = {{"rows", po.rows}, {"cols", po.cols}};
  transform["input"] = a.input;

  const std::filesystem::path dir(a.out_dir);
  AtomicOutput out;
  out.add(dir / "profile.npy", encode_npy(profile));
  out.add(dir / "profile.png", encode_png(render_channels(profile)));
  out.add(dir / "points.ply", encode_ply_points(points));
  out.add(dir / "transform.json", transform.dump(2) + "\n");
  out.commit();
  const auto ms = [](auto d) { return std::chrono::duration<double, std::milli>(d).count(); };
  std::cout << a.input << ": " << mesh.num_vertices() << " vertices, " << mesh.num_faces() << " faces; load "
            << ms(t1 - t0) << " ms, convert " << ms(t2 - t1) << " ms; " << points.size() << " points -> "
            << a.out_dir << "\n";
}
}  // namespace

void add_convert_command(CLI::App& app) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* cmd = app.add_subcommand("convert", "mesh -> SUPPLE image (profile.npy, profile.png, points.ply, transform.json)");
  cmd->add_option("input", args->input, "mesh file (OBJ, PLY, OFF, STL, glTF, GLB)")->required();
  cmd->add_option("-o,--output", args->out_dir, "output directory")->required();
  cmd->add_option("--size", args->size, "image size Ha = Wa")->check(CLI::Range(8, 4096));
  cmd->add_flag("--no-align", args->no_align, "only centre and scale (no principal axes, no Lambda)");
  add_input_limit_options(cmd, args->limits);
  cmd->callback([args] { run_convert(*args); });
}

}  // namespace supple::cli
