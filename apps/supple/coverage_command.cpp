// supple coverage MESH...: projection coverage ratio (PCR, paper Table 6) of P_xyz, P_rsc
// (principal axes only) and P_rsc with Lambda, per channel and in total.
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "input_limits.h"
#include "geometry/canonical_frame.h"
#include "io/mesh_reader.h"
#include "mesh_inputs.h"
#include "profile/cartesian_profile.h"
#include "profile/coverage.h"
#include "profile/profile_inverse.h"
#include "profile/spherical_profile.h"

namespace supple::cli {

namespace {
struct CoverageArgs {
  std::vector<std::string> inputs;
  int size = 256;
  double radius = 1e-3;
  bool json = false;
  InputLimits limits;
};

using Row = std::array<double, 4>;  // 3 channels + total, in percent

Row pcr_of(const Mesh& canonical, const std::array<std::vector<Vec3>, 3>& pts, double radius) {
  CoverageOptions o;
  o.radius = radius;
  Row r;
  std::vector<Vec3> all;
  for (int c = 0; c < 3; ++c) {
    r[c] = 100 * coverage_ratio(canonical, pts[c], o);
    all.insert(all.end(), pts[c].begin(), pts[c].end());
  }
  r[3] = 100 * coverage_ratio(canonical, all, o);
  return r;
}

std::array<Row, 3> measure(const Mesh& mesh, int size, double radius) {
  CanonicalOptions co;
  co.alignment = Alignment::pca;
  const Mesh pca = to_canonical(mesh, estimate_canonical_frame(mesh, co));
  co.alignment = Alignment::lambda;
  const Mesh lam = to_canonical(mesh, estimate_canonical_frame(mesh, co));
  ProfileOptions po;
  po.rows = po.cols = size;
  CartesianOptions xo;
  xo.rows = xo.cols = size;
  const ImageStack xyz = convert_to_cartesian(pca, xo);
  const ImageStack rsc = convert_to_profile(pca, po), rscl = convert_to_profile(lam, po);
  std::array<std::vector<Vec3>, 3> a, b, c;
  for (int k = 0; k < 3; ++k) {
    a[k] = cartesian_points(xyz, k);
    b[k] = profile_points(rsc, ProfileChannel(k));
    c[k] = profile_points(rscl, ProfileChannel(k));
  }
  return {pcr_of(pca, a, radius), pcr_of(pca, b, radius), pcr_of(lam, c, radius)};
}

void run_coverage(const CoverageArgs& a) {
  static const char* kNames[3] = {"P_xyz", "P_rsc", "P_rsc+Lambda"};
  std::array<Row, 3> sum{};
  const auto files = collect_mesh_files(a.inputs);
  if (!a.json)
    std::cout << std::left << std::setw(34) << "mesh" << std::setw(14) << "projection" << std::right << std::setw(9)
              << "ch0 %" << std::setw(9) << "ch1 %" << std::setw(9) << "ch2 %" << std::setw(9) << "total %" << "\n";
  for (const auto& f : files) {
    const auto rows = measure(read_mesh(f, a.limits.mesh()), a.size, a.radius);
    for (int p = 0; p < 3; ++p) {
      for (int k = 0; k < 4; ++k) sum[p][k] += rows[p][k] / files.size();
      if (a.json) {
        std::cout << nlohmann::json{{"mesh", mesh_display_name(f)}, {"projection", kNames[p]}, {"channel0", rows[p][0]},
                                    {"channel1", rows[p][1]}, {"channel2", rows[p][2]}, {"total", rows[p][3]}}
                         .dump()
                  << "\n";
      } else {
        std::cout << std::left << std::setw(34) << mesh_display_name(f) << std::setw(14) << kNames[p] << std::right
                  << std::fixed << std::setprecision(1);
        for (double v : rows[p]) std::cout << std::setw(9) << v;
        std::cout << "\n";
      }
    }
  }
  if (!a.json && files.size() > 1)
    for (int p = 0; p < 3; ++p) {
      std::cout << std::left << std::setw(34) << "mean" << std::setw(14) << kNames[p] << std::right;
      for (double v : sum[p]) std::cout << std::setw(9) << v;
      std::cout << "\n";
    }
}
}  // namespace

void add_coverage_command(CLI::App& app) {
  auto args = std::make_shared<CoverageArgs>();
  CLI::App* cmd = app.add_subcommand("coverage", "projection coverage ratio (PCR) of P_xyz, P_rsc and P_rsc+Lambda");
  cmd->add_option("inputs", args->inputs, "mesh files or directories")->required();
  cmd->add_option("--size", args->size, "image size")->check(CLI::Range(8, 4096));
  cmd->add_option("--radius", args->radius, "a sample is covered by a point within this distance (canonical units)")
      ->check(CLI::Range(1e-6, 1.0));
  cmd->add_flag("--json", args->json, "one JSON object per mesh and projection");
  add_input_limit_options(cmd, args->limits);
  cmd->callback([args] { run_coverage(*args); });
}

}  // namespace supple::cli
