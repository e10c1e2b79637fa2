#pragma once
// Subcommands of the supple CLI. Each registers its options and callback on the app; callbacks
// throw supple::Error, which main() turns into one line on stderr and exit code 1.
#include <CLI/CLI.hpp>

namespace supple::cli {

void add_convert_command(CLI::App& app);
void add_coverage_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_generate_command(CLI::App& app);
void add_skin_command(CLI::App& app);
#ifdef SUPPLE_HAVE_TORCH
void add_train_command(CLI::App& app);
void add_extract_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_bench_nn_command(CLI::App& app);  ///< after add_bench_command
#endif

}  // namespace supple::cli
