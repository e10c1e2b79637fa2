#pragma once
// A torch module's parameters and buffers to and from a weight file (io/weight_file.h,
// safetensors), by their dotted names ("encoder.0.c1.weight").
#include <torch/torch.h>

#include <filesystem>

namespace supple::nn {

/// Writes every parameter and buffer of `module` (as float32 on the CPU) atomically to `path`.
void save_module_weights(const torch::nn::Module& module, const std::filesystem::path& path);

/// Copies the file's tensors into `module`. Throws InputError naming the file when it cannot be
/// read, or when a parameter or buffer of the module is missing from it or has another shape, or
/// the file holds a tensor the module lacks.
void load_module_weights(torch::nn::Module& module, const std::filesystem::path& path);

/// Copies each tensor of the file whose name and shape match one of the module's parameters;
/// returns how many. With grow_outputs, a tensor that is shorter than the module's along its
/// first dimension only (the output channels of a layout that gained joints at its end) fills
/// the first rows, and the rest keeps its initialisation. Throws InputError naming an
/// unreadable file.
int copy_matching_weights(torch::nn::Module& module, const std::filesystem::path& path, bool grow_outputs = false);

}  // namespace supple::nn
