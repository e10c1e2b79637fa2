// supple bench nn: forward time of each module (random weights and inputs, same architecture as
// the trained ones) at batch 1 and at batch B, and the estimated embed time of a whole skeleton
// for each method (joints: one pass; branches: the recurrent assembly). For bodies and hands also
// the zoom module at its views' size (profile/zoom_view.h), batch B being the views extract makes
// (skeleton/zoom_refinement.h, zoom_looks: a body's 2, a hand's 9).
#include <torch/torch.h>

#include <chrono>
#include <iomanip>
#include <iostream>

#include "category/category_layout.h"
#include "commands.h"
#include "nn/backbone.h"
#include "profile/zoom_view.h"
#include "skeleton/zoom_refinement.h"

namespace supple::cli {

namespace {
double forward_ms(nn::Backbone& m, int batch, int in, int repeat, int size = 128) {
  torch::NoGradGuard g;
  const torch::Tensor x = torch::rand({batch, in, size, size}).contiguous(torch::MemoryFormat::ChannelsLast);
  m->forward(x);  // warm-up
  const auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < repeat; ++r) m->forward(x);
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / repeat;
}
}  // namespace

void add_bench_nn_command(CLI::App& app) {
  auto threads = std::make_shared<int>(1);
  CLI::App* bench = app.get_subcommand("bench");
  CLI::App* cmd = bench->add_subcommand("nn", "forward time of the modules at 128 x 128");
  cmd->add_option("--torch-threads", *threads, "LibTorch threads (extract uses 1)")->check(CLI::Range(1, 64));
  cmd->callback([threads] {
    torch::set_num_threads(*threads);
    std::cout << std::left << std::setw(11) << "category" << std::setw(9) << "module" << std::right << std::setw(12)
              << "batch1_ms" << std::setw(12) << "batchB_ms" << "\n";
    for (Category c : {Category::body, Category::hand, Category::quadruped}) {
      const CategoryLayout l = category_layout(c);
      const int B = l.num_branches();
      int T = 0;
      for (const Branch& b : l.branches) T = std::max(T, int(b.joints.size()));
      struct M {
        const char* name;
        int in, out;
      };
      double t[5][2];
      const M mods[5] = {{"locnet", 3, 3 * B}, {"eraser", 6, 3}, {"filter", 9, 3}, {"mounter", 3 * B, 3}, {"joints", 3, 3 * l.num_joints()}};
      for (int k = 0; k < 5; ++k) {
        nn::BackboneOptions o;
        o.in_channels = mods[k].in;
        o.out_channels = mods[k].out;
        nn::Backbone m(o);
        m->eval();
        nn::to_channels_last(*m);
        t[k][0] = forward_ms(m, 1, mods[k].in, 5);
        t[k][1] = forward_ms(m, B, mods[k].in, 3);
        std::cout << std::left << std::setw(11) << category_name(c) << std::setw(9) << mods[k].name << std::right
                  << std::fixed << std::setprecision(1) << std::setw(12) << t[k][0] << std::setw(12) << t[k][1] << "\n";
      }
      // locnet once, T rounds of eraser + filter on all B branches, B mounter calls; batched, or
      // one branch at a time as extract runs on the CPU
      const double batched = t[0][0] + T * (t[1][1] + t[2][1]) + B * t[3][0];
      const double single = t[0][0] + T * B * (t[1][0] + t[2][0]) + B * t[3][0];
      std::cout << std::left << std::setw(11) << category_name(c) << "embed estimate: joints " << std::fixed
                << std::setprecision(0) << t[4][0] << " ms; branches (T = " << T << ", B = " << B << ") batched " << batched
                << " ms, one at a time " << single << " ms\n";
      const int views = int(zoom_looks(c, zoom_placed_joints(c)).size());
      if (views == 0) continue;
      nn::BackboneOptions o;
      o.out_channels = 6;
      nn::Backbone zoom(o);
      zoom->eval();
      nn::to_channels_last(*zoom);
      const int size = ZoomOptions{}.heatmap_size;
      std::cout << std::left << std::setw(11) << category_name(c) << std::setw(9) << ("zoom" + std::to_string(size)) << std::right
                << std::fixed << std::setprecision(1) << std::setw(12) << forward_ms(zoom, 1, 3, 5, size) << std::setw(12)
                << forward_ms(zoom, views, 3, 3, size) << "\n";
    }
  });
}

}  // namespace supple::cli
