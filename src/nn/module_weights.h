#pragma once
// A torch module's parameters and buffers to and from a weight file (io/weight_file.h,
// safetensors), by their dotted names ("encoder.0.c1.weight").
#include <torch/torch.h>

#include <filesystem>
#include <string>
#include <vector>

namespace supple::nn {

/// Writes every parameter and buffer of `module` (as float32 on the CPU) atomically to `path`.
void save_module_weights(const torch::nn::Module& module, const std::filesystem::path& path);

/// Copies the file's tensors into `module`. Throws InputError naming the file when it cannot be
/// read, or when a parameter or buffer of the module is missing from it or has another shape, or
/// the file holds a tensor the module lacks.
void load_module_weights(torch::nn::Module& module, const std::filesystem::path& path);

/// How the output layers of a saved model of another joint layout map onto a module's.
struct OutputRows {
  std::vector<std::string> layers;  ///< parameter-name prefixes of the output layers
  std::vector<int> rows;            ///< per output channel of the module: the file's channel, or -1
};

/// Copies each tensor of the file whose name and shape match one of the module's parameters;
/// returns how many. With `remap`, the tensors of its output layers are copied row by row
/// instead, when they differ from the module's along their first dimension at most: the
/// module's row c takes the file's row remap->rows[c], and keeps its initialisation where that
/// is -1 or past the file's rows. Throws InputError naming an unreadable file.
int copy_matching_weights(torch::nn::Module& module, const std::filesystem::path& path,
                          const OutputRows* remap = nullptr);

}  // namespace supple::nn
