// supple: skeleton extraction with spherical unwrapping profiles.
#include <tbb/global_control.h>

#include <iostream>
#include <memory>
#include <thread>

#include "commands.h"
#include "core/errors.h"

int main(int argc, char** argv) {
  CLI::App app{"supple: animation skeletons from meshes, scans and point clouds (SUPPLE method)"};
  app.require_subcommand(1);
  int threads = 0;
  app.add_option("--threads", threads, "worker threads (0: all cores)")->check(CLI::NonNegativeNumber);
  std::unique_ptr<tbb::global_control> limit;
  app.parse_complete_callback([&] {
    if (threads > 0) limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
  });
  supple::cli::add_convert_command(app);
  supple::cli::add_coverage_command(app);
  supple::cli::add_generate_command(app);
  supple::cli::add_skin_command(app);
  supple::cli::add_bench_command(app);
#ifdef SUPPLE_HAVE_TORCH
  supple::cli::add_train_command(app);
  supple::cli::add_extract_command(app);
  supple::cli::add_eval_command(app);
  supple::cli::add_bench_nn_command(app);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const supple::Error& e) {
    std::cerr << "supple: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "supple: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
