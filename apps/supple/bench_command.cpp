// supple bench convert: time of the scan-conversion and brute-force Mesh -> SUPPLE paths, per
// channel, on generated bumpy spheres (~0.7K, 7K, 70K, 700K vertices) and the shared real meshes.
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "geometry/canonical_frame.h"
#include "geometry/primitive_shapes.h"
#include "io/mesh_reader.h"
#include "mesh_inputs.h"
#include "profile/spherical_profile.h"
#include "progress_bar.h"
#include "synth/shape_source.h"

namespace supple::cli {

namespace {
struct BenchArgs {
  bool json = false;
  int jobs = 1, size = 256, repeat = 5;
  double reference_budget = 2e9;  // pixel-triangle tests the brute force may take per channel
  std::string realdata = "../shared/realdata";
};

struct BenchMesh {
  std::string name;
  Mesh mesh;
};

double time_ms(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double median_ms(int repeat, const std::function<void()>& f) {
  std::vector<double> t;
  for (int r = 0; r < repeat; ++r) t.push_back(time_ms(f));
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

std::vector<BenchMesh> bench_meshes(const BenchArgs& a) {
  std::vector<BenchMesh> out;
  for (int rings : {19, 59, 187, 592}) {
    Mesh m = make_uv_sphere(rings, 2 * rings, 1.0, 0.15);
    out.push_back({"bumpy_sphere_" + std::to_string(m.num_vertices()), std::move(m)});
  }
  if (std::filesystem::is_directory(a.realdata))
    for (const auto& f : collect_mesh_files({a.realdata})) out.push_back({mesh_display_name(f), read_mesh(f)});
  else if (!a.json)
    std::cout << "(no real meshes: " << a.realdata << " not found)\n";
  return out;
}

void report(const BenchArgs& a, const std::string& mesh, std::size_t verts, const std::string& channel, double fast,
            double ref) {
  if (a.json) {
    nlohmann::json j{{"mesh", mesh}, {"vertices", verts}, {"channel", channel}, {"fast_ms", fast}, {"threads", a.jobs}};
    j["reference_ms"] = ref < 0 ? nlohmann::json(nullptr) : nlohmann::json(ref);
    std::cout << j.dump() << std::endl;
    return;
  }
  std::cout << std::left << std::setw(34) << mesh << std::right << std::setw(9) << verts << "  " << std::left
            << std::setw(10) << channel << std::right << std::fixed << std::setprecision(2) << std::setw(10) << fast;
  if (ref < 0) std::cout << std::setw(12) << "-" << std::setw(10) << "-";
  else std::cout << std::setw(12) << ref << std::setw(9) << std::setprecision(0) << ref / fast << "x";
  std::cout << std::setw(4) << a.jobs << std::endl;
}

void run_bench(const BenchArgs& a) {
  tbb::task_arena arena(a.jobs);
  if (!a.json)
    std::cout << "Mesh -> SUPPLE at " << a.size << "x" << a.size << ", median of " << a.repeat << " runs\n"
              << std::left << std::setw(34) << "mesh" << std::right << std::setw(9) << "vertices" << "  " << std::left
              << std::setw(10) << "channel" << std::right << std::setw(10) << "fast_ms" << std::setw(12)
              << "reference_ms" << std::setw(10) << "speed-up" << std::setw(4) << "thr" << std::endl;
  for (const BenchMesh& bm : bench_meshes(a)) {
    const Mesh canonical = to_canonical(bm.mesh, estimate_canonical_frame(bm.mesh));
    ProfileOptions fast, ref;
    fast.rows = fast.cols = ref.rows = ref.cols = a.size;
    ref.method = ProfileMethod::brute_force;
    const bool run_ref = double(canonical.num_faces()) * a.size * a.size <= a.reference_budget;
    ImageStack out(3, a.size, a.size);
    double total_ref = 0;
    for (ProfileChannel c : {ProfileChannel::ray, ProfileChannel::longitude, ProfileChannel::latitude}) {
      double tf = 0, tr = -1;
      arena.execute([&] {
        tf = median_ms(a.repeat, [&] { convert_channel(canonical, c, fast, out); });
        if (run_ref) tr = time_ms([&] { convert_channel(canonical, c, ref, out); });
      });
      total_ref += tr;
      report(a, bm.name, bm.mesh.num_vertices(), channel_name(c), tf, tr);
    }
    // all three as extraction converts them: P_r and P_s share one pass (convert_to_profile)
    double all_fast = 0;
    arena.execute([&] { all_fast = median_ms(a.repeat, [&] { out = convert_to_profile(canonical, fast); }); });
    report(a, bm.name, bm.mesh.num_vertices(), "all", all_fast, run_ref ? total_ref : -1);
  }
}
struct GenerateBenchArgs {
  std::vector<std::string> categories = {"body", "hand", "quadruped"};
  std::size_t count = 50;
  std::uint64_t seed = 1;
  std::string makehuman = "../shared/makehuman";
  bool json = false;
};

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[std::min(v.size() - 1, std::size_t(q * (v.size() - 1) + 0.5))];
}

/// Generation rate (one thread) and variety: per bone, the spread of its share of the total
/// bone length; per joint with a grandparent, the spread of the bend angle at its parent.
void run_bench_generate(const GenerateBenchArgs& a) {
  if (!a.json)
    std::cout << std::left << std::setw(11) << "category" << std::right << std::setw(8) << "shapes" << std::setw(10)
              << "shapes/s" << std::setw(10) << "vertices" << std::setw(15) << "bone_ratio_cv" << std::setw(16)
              << "angle_5-95_deg" << std::setw(14) << "angle_max_deg" << std::endl;
  tbb::task_arena arena(1);
  for (const std::string& name : a.categories) {
    const Category c = parse_category(name);
    const ShapeSource source(c, a.makehuman);
    const CategoryLayout layout = category_layout(c);
    const int n = layout.num_joints();
    std::vector<std::vector<double>> ratio(n), angle(n);
    double seconds = 0, vertices = 0;
    ProgressBar bar("bench generate " + name, a.count, !a.json);
    for (std::size_t i = 0; i < a.count; ++i) {
      GeneratedShape shape;
      seconds += time_ms([&] { arena.execute([&] { shape = source(ShapeSource::shape_seed(a.seed, i)); }); }) / 1000;
      vertices += shape.mesh.num_vertices();
      const auto& j = shape.skeleton.joints;
      double total = 0;
      for (int k = 0; k < n; ++k)
        if (j[k].parent >= 0) total += (j[k].pos - j[j[k].parent].pos).norm();
      for (int k = 0; k < n; ++k) {
        const int p = j[k].parent;
        if (p < 0) continue;
        ratio[k].push_back((j[k].pos - j[p].pos).norm() / total);
        const int g = j[p].parent;
        if (g < 0) continue;
        const Vec3 u = (j[p].pos - j[g].pos).normalized(), w = (j[k].pos - j[p].pos).normalized();
        angle[k].push_back(std::acos(std::clamp(u.dot(w), -1.0, 1.0)) * 180 / M_PI);
      }
      bar.update(i + 1);
    }
    double cv = 0, range = 0, range_max = 0;
    int nb = 0, na = 0;
    for (int k = 0; k < n; ++k) {
      if (!ratio[k].empty()) {
        double m = 0, s2 = 0;
        for (double r : ratio[k]) m += r;
        m /= ratio[k].size();
        for (double r : ratio[k]) s2 += (r - m) * (r - m);
        cv += std::sqrt(s2 / ratio[k].size()) / m, ++nb;
      }
      if (!angle[k].empty()) {
        const double r = percentile(angle[k], 0.95) - percentile(angle[k], 0.05);
        range += r, ++na, range_max = std::max(range_max, r);
      }
    }
    cv /= std::max(1, nb);
    range /= std::max(1, na);
    const double rate = a.count / seconds, verts = vertices / a.count;
    if (a.json) {
      std::cout << nlohmann::json{{"category", name}, {"shapes", a.count}, {"shapes_per_s", rate}, {"mean_vertices", verts},
                                  {"bone_ratio_cv", cv}, {"angle_range_deg", range}, {"angle_range_max_deg", range_max}}
                       .dump()
                << std::endl;
    } else {
      std::cout << "\r" << std::left << std::setw(11) << name << std::right << std::setw(8) << a.count << std::fixed
                << std::setprecision(1) << std::setw(10) << rate << std::setw(10) << std::setprecision(0) << verts
                << std::setw(15) << std::setprecision(3) << cv << std::setw(16) << std::setprecision(1) << range
                << std::setw(14) << range_max << std::endl;
    }
  }
}
}  // namespace

void add_bench_command(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "benchmarks");
  bench->require_subcommand(1);
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = bench->add_subcommand("convert", "Mesh -> SUPPLE conversion: scan conversion vs brute force");
  cmd->add_flag("--json", args->json, "one JSON object per line");
  cmd->add_option("-j,--jobs", args->jobs, "threads")->check(CLI::Range(1, 256));
  cmd->add_option("--size", args->size, "image size")->check(CLI::Range(8, 4096));
  cmd->add_option("--repeat", args->repeat, "runs of the fast path per measurement (median)")->check(CLI::Range(1, 1000));
  cmd->add_option("--reference-budget", args->reference_budget,
                  "run the brute force only where triangles x pixels is at most this");
  cmd->add_option("--realdata", args->realdata, "directory of real meshes (skipped when missing)");
  cmd->callback([args] { run_bench(*args); });

  auto gargs = std::make_shared<GenerateBenchArgs>();
  CLI::App* gen = bench->add_subcommand("generate", "shape generation rate (one thread) and variety of the skeletons");
  gen->add_option("--category", gargs->categories, "categories (default: all three)");
  gen->add_option("--count", gargs->count, "shapes per category")->check(CLI::Range(std::size_t(1), std::size_t(1000000)));
  gen->add_option("--seed", gargs->seed, "run seed");
  gen->add_option("--makehuman", gargs->makehuman, "MakeHuman data directory");
  gen->add_flag("--json", gargs->json, "one JSON object per category");
  gen->callback([gargs] { run_bench_generate(*gargs); });
}

}  // namespace supple::cli
