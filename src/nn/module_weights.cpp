#include "nn/module_weights.h"

#include <algorithm>
#include <map>

#include "core/errors.h"
#include "io/weight_file.h"

namespace supple::nn {

namespace {

/// Parameters and buffers by name (a module's tensors share storage with these handles).
std::map<std::string, torch::Tensor> named_tensors(const torch::nn::Module& module) {
  std::map<std::string, torch::Tensor> out;
  for (const auto& p : module.named_parameters(true)) out[p.key()] = p.value();
  for (const auto& b : module.named_buffers(true)) out[b.key()] = b.value();
  return out;
}

void copy_into(torch::Tensor& target, const NamedArray& a) {
  torch::NoGradGuard guard;
  const torch::Tensor src = torch::from_blob(const_cast<float*>(a.values.data()), a.shape, torch::kFloat32);
  target.copy_(src);
}

}  // namespace

void save_module_weights(const torch::nn::Module& module, const std::filesystem::path& path) {
  std::vector<NamedArray> arrays;
  for (const auto& [name, t] : named_tensors(module)) {
    const torch::Tensor c = t.detach().to(torch::kCPU, torch::kFloat32).contiguous();
    NamedArray a{name, std::vector<std::int64_t>(c.sizes().begin(), c.sizes().end()), {}};
    a.values.assign(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
    arrays.push_back(std::move(a));
  }
  write_weight_file(path, arrays);
}

void load_module_weights(torch::nn::Module& module, const std::filesystem::path& path) {
  const std::vector<NamedArray> arrays = read_weight_file(path);
  std::map<std::string, torch::Tensor> tensors = named_tensors(module);
  // every check before the first copy: a file that does not fit leaves the module as it was
  std::map<std::string, const NamedArray*> by_name;
  for (const NamedArray& a : arrays) {
    const auto it = tensors.find(a.name);
    if (it == tensors.end()) throw InputError(path.string(), "holds tensor \"" + a.name + "\" the model lacks");
    if (it->second.sizes() != torch::IntArrayRef(a.shape))
      throw InputError(path.string(), "tensor \"" + a.name + "\" has another shape than the model's");
    by_name[a.name] = &a;
  }
  for (const auto& [name, t] : tensors)
    if (!by_name.count(name)) throw InputError(path.string(), "lacks the model's tensor \"" + name + "\"");
  for (auto& [name, t] : tensors) copy_into(t, *by_name.at(name));
}

int copy_matching_weights(torch::nn::Module& module, const std::filesystem::path& path, const OutputRows* remap) {
  std::map<std::string, torch::Tensor> tensors = named_tensors(module);
  const auto is_output = [&](const std::string& name) {
    return remap && std::any_of(remap->layers.begin(), remap->layers.end(),
                                [&](const std::string& l) { return name.rfind(l, 0) == 0; });
  };
  int copied = 0;
  for (const NamedArray& a : read_weight_file(path)) {
    const auto it = tensors.find(a.name);
    if (it == tensors.end()) continue;
    const auto sizes = it->second.sizes();
    if (!is_output(a.name)) {
      if (sizes != torch::IntArrayRef(a.shape)) continue;
      copy_into(it->second, a);
      ++copied;
      continue;
    }
    const bool rows = !a.shape.empty() && a.shape.size() == sizes.size() &&
                      std::int64_t(remap->rows.size()) == sizes[0] &&
                      std::equal(a.shape.begin() + 1, a.shape.end(), sizes.begin() + 1);
    if (!rows) continue;
    torch::NoGradGuard guard;
    const torch::Tensor src = torch::from_blob(const_cast<float*>(a.values.data()), a.shape, torch::kFloat32);
    for (std::int64_t c = 0; c < sizes[0]; ++c) {
      const int from = remap->rows[std::size_t(c)];
      if (from >= 0 && from < a.shape[0]) it->second.narrow(0, c, 1).copy_(src.narrow(0, from, 1));
    }
    ++copied;
  }
  return copied;
}

}  // namespace supple::nn
