#include "nn/torch_networks.h"

#include <fstream>

#include "core/errors.h"
#include "io/model_description.h"
#include "nn/backbone.h"
#include "nn/module_weights.h"

namespace supple::nn {

namespace {

/// Loads <name>.safetensors with its description; `profile` receives the SUPPLE variant it was
/// trained on. `outputs`: the names of the maps the layout expects (one per 3 output channels),
/// checked against the record's when it names them.
Backbone load_module(const std::filesystem::path& dir, const std::string& name, int in, int out,
                     ProfileVariant& profile, const std::vector<std::string>& outputs = {},
                     ModelDescription* record = nullptr) {
  const auto weights = dir / (name + ".safetensors"), arch = dir / (name + ".json");
  if (!std::filesystem::exists(weights)) throw InputError(weights.string(), "model file not found (train it with `supple train`)");
  const ModelDescription d = read_model_description(arch);
  if (d.in_channels != in || d.out_channels != out)
    throw InputError(arch.string(), "model has " + std::to_string(d.in_channels) + " -> " + std::to_string(d.out_channels) +
                                        " channels, expected " + std::to_string(in) + " -> " + std::to_string(out));
  if (!d.outputs.empty() && !outputs.empty() && d.outputs != outputs)
    throw InputError(arch.string(), "model maps other joints or branches than the category's layout (trained for "
                                    "another layout: retrain it)");
  try {
    profile = parse_profile_variant(d.profile);
  } catch (const InvalidArgument& e) {
    throw InputError(arch.string(), e.what());
  }
  BackboneOptions o;
  o.in_channels = d.in_channels;
  o.out_channels = d.out_channels;
  o.widths = d.widths;
  Backbone m(o);
  load_module_weights(*m, weights);
  m->eval();
  to_channels_last(*m);
  if (record) *record = d;
  return m;
}

torch::Tensor to_tensor(const std::vector<std::vector<const ImageStack*>>& rows) {
  // rows[i] lists the stacks concatenated along channels for batch entry i
  int channels = 0;
  for (const ImageStack* s : rows[0]) channels += s->channels;
  const int H = rows[0][0]->rows, W = rows[0][0]->cols;
  torch::Tensor t = torch::empty({long(rows.size()), channels, H, W});
  for (std::size_t i = 0; i < rows.size(); ++i) {
    float* dst = t[long(i)].data_ptr<float>();
    for (const ImageStack* s : rows[i]) dst = std::copy(s->data.begin(), s->data.end(), dst);
  }
  return t.contiguous(torch::MemoryFormat::ChannelsLast);
}

std::vector<ImageStack> from_tensor(const torch::Tensor& t) {
  const torch::Tensor c = t.to(torch::kCPU).contiguous();
  std::vector<ImageStack> out;
  for (long i = 0; i < c.size(0); ++i) {
    ImageStack s(int(c.size(1)), int(c.size(2)), int(c.size(3)));
    std::memcpy(s.data.data(), c[i].data_ptr<float>(), s.data.size() * sizeof(float));
    out.push_back(std::move(s));
  }
  return out;
}

struct ModuleRunner {
  torch::Device device = torch::cuda::is_available() ? torch::kCUDA : torch::kCPU;
  /// One forward pass per entry: on this project's CPU a batch of B costs 10-20x a single pass
  /// (`supple bench nn`), so entries run one at a time there; CUDA takes the whole batch.
  std::vector<ImageStack> run(Backbone& m, const std::vector<std::vector<const ImageStack*>>& rows) {
    torch::NoGradGuard g;
    if (device.is_cuda()) return from_tensor(m->forward(to_tensor(rows).to(device)).first);
    std::vector<ImageStack> out;
    for (const auto& row : rows) out.push_back(std::move(from_tensor(m->forward(to_tensor({row})).first)[0]));
    return out;
  }
};

}  // namespace

struct TorchAssemblyNetworks::Impl : ModuleRunner {
  Backbone locnet{nullptr}, eraser{nullptr}, filter{nullptr}, mounter{nullptr};
  ProfileVariant profile = ProfileVariant::standard;
};

TorchAssemblyNetworks::TorchAssemblyNetworks(const std::filesystem::path& dir, const std::filesystem::path& eraser_dir,
                                             const CategoryLayout& layout)
    : impl_(std::make_unique<Impl>()) {
  const int B = layout.num_branches();
  // every module must take the images of the same variant: the eraser's decides
  impl_->eraser = load_module(eraser_dir, "eraser", 6, 3, impl_->profile);
  const auto load = [this](const std::filesystem::path& d, const std::string& name, int in, int out,
                           const std::vector<std::string>& outputs = {}) {
    ProfileVariant profile;
    Backbone m = load_module(d, name, in, out, profile, outputs);
    if (profile != impl_->profile)
      throw InputError((d / (name + ".json")).string(), std::string("trained on the ") + profile_variant_name(profile) +
                                                            " variant, the eraser on the " + profile_variant_name(impl_->profile) +
                                                            " one; the branch method needs one variant throughout");
    return m;
  };
  impl_->locnet = load(dir, "locnet", 3, 3 * B, layout.branch_names());
  impl_->filter = load(dir, "filter", 9, 3);
  impl_->mounter = load(dir, "mounter", 3 * B, 3);
  for (Backbone* m : {&impl_->locnet, &impl_->filter, &impl_->mounter, &impl_->eraser}) (*m)->to(impl_->device);
}

TorchAssemblyNetworks::~TorchAssemblyNetworks() = default;

ProfileVariant TorchAssemblyNetworks::profile_variant() const { return impl_->profile; }

ImageStack TorchAssemblyNetworks::locate(const ImageStack& profile) { return impl_->run(impl_->locnet, {{&profile}})[0]; }

std::vector<ImageStack> TorchAssemblyNetworks::erase(const std::vector<ImageStack>& joint, const std::vector<ImageStack>& rem) {
  std::vector<std::vector<const ImageStack*>> rows;
  for (std::size_t b = 0; b < joint.size(); ++b) rows.push_back({&joint[b], &rem[b]});
  return impl_->run(impl_->eraser, rows);
}

std::vector<ImageStack> TorchAssemblyNetworks::filter(const std::vector<ImageStack>& prev, const std::vector<ImageStack>& rem,
                                                      const ImageStack& profile) {
  std::vector<std::vector<const ImageStack*>> rows;
  for (std::size_t b = 0; b < prev.size(); ++b) rows.push_back({&prev[b], &rem[b], &profile});
  return impl_->run(impl_->filter, rows);
}

ImageStack TorchAssemblyNetworks::mount(int, const ImageStack& own, const std::vector<ImageStack>& others) {
  std::vector<const ImageStack*> row = {&own};
  for (const ImageStack& o : others) row.push_back(&o);
  return impl_->run(impl_->mounter, {row})[0];
}

}  // namespace supple::nn

namespace supple::nn {

struct TorchJointNetwork::Impl : ModuleRunner {
  Backbone joints{nullptr};
  ProfileVariant profile = ProfileVariant::standard;
};

TorchJointNetwork::TorchJointNetwork(const std::filesystem::path& dir, const CategoryLayout& layout)
    : impl_(std::make_unique<Impl>()) {
  impl_->joints = load_module(dir, "joints", 3, 3 * layout.num_joints(), impl_->profile, layout.joint_names);
  impl_->joints->to(impl_->device);
}

TorchJointNetwork::~TorchJointNetwork() = default;

ImageStack TorchJointNetwork::joint_maps(const ImageStack& profile) { return impl_->run(impl_->joints, {{&profile}})[0]; }

ProfileVariant TorchJointNetwork::profile_variant() const { return impl_->profile; }

}  // namespace supple::nn

namespace supple::nn {

struct TorchZoomNetwork::Impl : ModuleRunner {
  Backbone zoom{nullptr};
  ZoomOptions view;
};

TorchZoomNetwork::TorchZoomNetwork(const std::filesystem::path& dir) : impl_(std::make_unique<Impl>()) {
  ProfileVariant profile = ProfileVariant::standard;
  ModelDescription d;
  impl_->zoom = load_module(dir, "zoom", 3, 6, profile, {"joint", "child"}, &d);
  const auto arch = dir / "zoom.json";
  if (profile != ProfileVariant::standard) throw InputError(arch.string(), "a zoom model must take the standard images");
  if (d.zoom_radius <= 0 || d.heatmap_size <= 0 || d.profile_size <= 0)
    throw InputError(arch.string(), "a zoom model's record must give \"zoom_radius\", \"heatmap_size\" and \"profile_size\"");
  impl_->view.radius = d.zoom_radius;
  impl_->view.heatmap_size = d.heatmap_size;
  impl_->view.profile_size = d.profile_size;
  impl_->zoom->to(impl_->device);
}

TorchZoomNetwork::~TorchZoomNetwork() = default;

std::vector<ImageStack> TorchZoomNetwork::maps(const std::vector<ImageStack>& images) {
  std::vector<std::vector<const ImageStack*>> rows;
  for (const ImageStack& i : images) rows.push_back({&i});
  return impl_->run(impl_->zoom, rows);
}

const ZoomOptions& TorchZoomNetwork::view() const { return impl_->view; }

}  // namespace supple::nn
