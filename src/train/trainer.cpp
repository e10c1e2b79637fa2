#include "train/trainer.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/errors.h"
#include "heatmap/joint_heatmap.h"
#include "io/model_description.h"
#include "nn/backbone.h"
#include "nn/module_weights.h"
#include "profile/zoom_view.h"
#include "train/learning_rate_schedule.h"
#include "train/training_log.h"
#include "train/training_sample.h"

namespace supple {

namespace {

using Batch = std::vector<NetSample>;

std::string share_text(double share) {
  std::ostringstream text;
  text << share;
  return text.str();
}

torch::Tensor stack_images(const std::vector<const ImageStack*>& images) {
  const ImageStack& f = *images[0];
  torch::Tensor t = torch::empty({long(images.size()), f.channels, f.rows, f.cols});
  for (std::size_t k = 0; k < images.size(); ++k)
    std::memcpy(t[long(k)].data_ptr<float>(), images[k]->data.data(), images[k]->data.size() * sizeof(float));
  return t;
}

torch::Tensor inputs_of(const Batch& b) {
  std::vector<const ImageStack*> p;
  for (const auto& s : b) p.push_back(&s.input);
  return stack_images(p).contiguous(torch::MemoryFormat::ChannelsLast);
}

torch::Tensor targets_of(const Batch& b) {
  std::vector<const ImageStack*> p;
  for (const auto& s : b) p.push_back(&s.target);
  return stack_images(p);
}

/// The targets with each 3-channel group g moved from group mirror[g] (the mirrored labelling).
torch::Tensor mirrored_targets_of(const Batch& b, const std::vector<int>& mirror) {
  const int H = b[0].target.rows, W = b[0].target.cols, G = b[0].target.channels / 3;
  torch::Tensor t = torch::empty({long(b.size()), 3L * G, H, W});
  const std::size_t plane = std::size_t(3) * H * W;
  for (std::size_t i = 0; i < b.size(); ++i) {
    float* dst = t[long(i)].data_ptr<float>();
    for (int g = 0; g < G; ++g) std::memcpy(dst + g * plane, b[i].target.data.data() + mirror[g] * plane, plane * sizeof(float));
  }
  return t;
}

/// What the training batches are made of: batch `step` holds shapes step * batch ... of the run
/// seed.
struct BatchRecipe {
  Module module;
  const ShapeSource* source;  ///< null for the eraser
  const CategoryLayout* layout;
  std::uint64_t seed;
  int batch;
  SampleOptions sample;
};

/// Bounded producer-consumer queue of batches made by one background thread, from step `first`.
class BatchQueue {
 public:
  BatchQueue(const BatchRecipe& r, std::int64_t first)
      : worker_([r, first, this] {
          for (std::int64_t step = first;; ++step) {
            Batch b;
            for (int i = 0; i < r.batch; ++i)
              b.push_back(make_net_sample(r.module, r.source, *r.layout,
                                          ShapeSource::shape_seed(r.seed, std::size_t(step * r.batch + i)), r.sample));
            std::unique_lock<std::mutex> lock(m_);
            cv_.wait(lock, [&] { return stop_ || q_.size() < 4; });
            if (stop_) return;
            q_.push_back(std::move(b));
            cv_.notify_all();
          }
        }) {}
  ~BatchQueue() {
    {
      std::lock_guard<std::mutex> lock(m_);
      stop_ = true;
    }
    cv_.notify_all();
    worker_.join();
  }
  Batch pop() {
    std::unique_lock<std::mutex> lock(m_);
    cv_.wait(lock, [&] { return !q_.empty(); });
    Batch b = std::move(q_.front());
    q_.pop_front();
    cv_.notify_all();
    return b;
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<Batch> q_;
  bool stop_ = false;
  std::thread worker_;
};

/// Mean of (1 + w y) (out - y)^2 per sample, [N]: plain MSE for w = 0.
torch::Tensor per_sample_loss(const torch::Tensor& out, const torch::Tensor& y, double w) {
  const torch::Tensor se = (out - y).pow(2);
  return (w > 0 ? (1 + w * y) * se : se).mean({1, 2, 3});
}

/// The same over the batch (every sample has as many elements).
torch::Tensor heatmap_loss(const torch::Tensor& out, const torch::Tensor& y, double w) { return per_sample_loss(out, y, w).mean(); }

/// Joint groups of the mirrored labelling (joints module: each joint takes its mirror joint's
/// maps); empty when the layout has no mirror joints or the module is another.
std::vector<int> mirror_groups(Module m, const CategoryLayout& layout) {
  if (m != Module::joints) return {};
  const std::vector<int> mj = mirror_joints(layout);
  for (int j = 0; j < layout.num_joints(); ++j)
    if (mj[j] != j) return mj;
  return {};
}

struct Validation {
  double loss = 0, joint_error = 0, count_accuracy = 0;
};

/// Validation loss; the error (canonical units x 100; `unit`: canonical units per unit of the
/// maps' frame) of the joint the output encodes (locnet: the root, parsed from the summed branch
/// maps; filter, mounter: the single joint; joints: the mean over all joints, under its
/// labelling or the mirrored one; zoom: the mean of its two, `mirror` the identity); and, for locnet, the share of branches whose peak count minus one
/// gives their joint count.
Validation validate(nn::Backbone& model, const Batch& val, const torch::Device& device, const std::vector<int>& mirror,
                    HeatmapFrame frame, double unit) {
  torch::NoGradGuard guard;
  model->eval();
  Validation v;
  const int hb = val[0].target.rows, wb = val[0].target.cols;
  int counted = 0, located = 0;
  for (std::size_t k = 0; k < val.size(); k += 8) {
    const Batch chunk(val.begin() + k, val.begin() + std::min(val.size(), k + 8));
    const torch::Tensor out = model->forward(inputs_of(chunk).to(device)).first.to(torch::kCPU).contiguous();
    v.loss += torch::mse_loss(out, targets_of(chunk)).item<double>() * chunk.size();
    for (std::size_t i = 0; i < chunk.size(); ++i) {
      const NetSample& s = chunk[i];
      const int groups = int(out.size(1)) / 3;
      if (!s.joints.empty()) {  // joints module: the mean error over every joint, either labelling
        double e = 0, em = 0;
        for (int g = 0; g < groups; ++g) {
          ImageStack one(3, hb, wb);
          std::memcpy(one.data.data(), out[long(i)].data_ptr<float>() + std::size_t(3 * g) * hb * wb, one.data.size() * 4);
          const Vec3 p = to_cartesian(parse_joint(one, frame).position);
          e += (p - to_cartesian(s.joints[g])).norm();
          em += (p - to_cartesian(s.joints[mirror[g]])).norm();
        }
        v.joint_error += 100 * unit * std::min(e, em) / groups;
        ++located;
        continue;
      }
      ImageStack sum(3, hb, wb);
      for (int g = 0; g < groups; ++g) {
        ImageStack one(3, hb, wb);
        std::memcpy(one.data.data(), out[long(i)].data_ptr<float>() + std::size_t(3 * g) * hb * wb, one.data.size() * 4);
        for (std::size_t p = 0; p < sum.data.size(); ++p) sum.data[p] += one.data[p];
        if (g < int(s.branch_joint_counts.size())) {
          v.count_accuracy += count_peaks(one, {}, frame) - 1 == s.branch_joint_counts[g];
          ++counted;
        }
      }
      if (s.has_joint) {
        v.joint_error += 100 * (to_cartesian(parse_joint(sum, frame).position) - to_cartesian(s.joint)).norm();
        ++located;
      }
    }
  }
  v.loss /= val.size();
  v.joint_error /= std::max(1, located);
  v.count_accuracy = counted ? v.count_accuracy / counted : 0.0;
  model->train();
  return v;
}

/// to = from, parameter by parameter (two modules of the same options).
void copy_parameters(const torch::nn::Module& from, torch::nn::Module& to) {
  torch::NoGradGuard guard;
  const auto src = from.parameters(true);
  auto dst = to.parameters(true);
  for (std::size_t k = 0; k < src.size(); ++k) dst[k].copy_(src[k]);
}

/// average = decay * average + (1 - decay) * model, parameter by parameter.
void blend_parameters(const torch::nn::Module& model, torch::nn::Module& average, double decay) {
  torch::NoGradGuard guard;
  const auto src = model.parameters(true);
  auto dst = average.parameters(true);
  for (std::size_t k = 0; k < src.size(); ++k) dst[k].mul_(decay).add_(src[k], 1 - decay);
}

/// Copies every parameter of a saved model whose name and shape match; the rest keeps its fresh
/// initialisation. For a model of the same category and module (its <module>.json beside it
/// says so) the output layers' maps are matched by warm_start_rows.
void warm_start(nn::Backbone& model, const std::filesystem::path& from, const TrainOptions& o,
                const std::vector<std::string>& outputs) {
  std::filesystem::path record = from;
  record.replace_extension(".json");
  std::optional<nn::OutputRows> remap;
  if (std::filesystem::exists(record)) {
    const ModelDescription d = read_model_description(record);
    if (d.category == category_name(o.category) && d.module == o.module)
      remap = nn::OutputRows{nn::BackboneImpl::output_layers(), warm_start_rows(d, outputs, model->options().out_channels)};
  }
  if (nn::copy_matching_weights(*model, from, remap ? &*remap : nullptr) == 0)
    throw InputError(from.string(), "no parameter fits the model being trained");
}

}  // namespace

std::vector<int> warm_start_rows(const ModelDescription& saved, const std::vector<std::string>& outputs, int channels) {
  std::vector<int> rows(std::size_t(std::max(0, channels)), -1);
  if (!saved.outputs.empty() && 3 * outputs.size() == rows.size()) {
    for (std::size_t g = 0; g < outputs.size(); ++g) {
      const auto at = std::find(saved.outputs.begin(), saved.outputs.end(), outputs[g]);
      if (at == saved.outputs.end()) continue;
      for (int k = 0; k < 3; ++k) rows[3 * g + std::size_t(k)] = 3 * int(at - saved.outputs.begin()) + k;
    }
  } else if (saved.outputs.empty() && saved.out_channels <= channels) {
    for (int c = 0; c < saved.out_channels; ++c) rows[std::size_t(c)] = c;
  }
  return rows;
}

TrainSummary train(const TrainOptions& o) {
  const Module module = parse_module(o.module);
  SUPPLE_CHECK(o.steps > 0 && o.batch > 0 && o.learning_rate > 0 && o.sigma > 0,
               "train: steps, batch, learning rate and sigma must be positive");
  SUPPLE_CHECK(o.partial_scan_share >= kMinPartialScanShare && o.partial_scan_share <= kMaxPartialScanShare,
               "train: the partial-scan share must lie in [" + share_text(kMinPartialScanShare) + ", " +
                   share_text(kMaxPartialScanShare) + "]");
  SUPPLE_CHECK(o.ema >= 0 && o.ema < 1, "train: the weight average's decay must lie in [0, 1)");
  SUPPLE_CHECK(o.lr_final < 0 || o.lr_final <= o.learning_rate, "train: the final learning rate must not exceed the initial one");
  SUPPLE_CHECK(o.lr_decay_start >= 0, "train: the decay's start step must not be negative");
  const LearningRateSchedule schedule{o.learning_rate, o.lr_final, o.lr_decay_start, o.steps};
  torch::manual_seed(o.seed);
  torch::set_num_threads(std::max(1, o.net_threads));  // the data thread takes another core
  const torch::Device device = torch::cuda::is_available() ? torch::kCUDA : torch::kCPU;
  const CategoryLayout layout = category_layout(o.category);
  if (module == Module::zoom && zoom_groups(o.category).empty())
    throw InvalidArgument(std::string("train: the zoom module has no joints to look at closer for ") + category_name(o.category) +
                          " (bodies and hands only)");
  const std::vector<int> mirror = mirror_groups(module, layout);
  // the eraser is universal: random points in the unit ball, no shapes
  std::unique_ptr<ShapeSource> source;
  if (module != Module::eraser) source = std::make_unique<ShapeSource>(o.category, o.makehuman, o.shapes);
  SampleOptions so;
  so.sigma = o.sigma;
  so.profile = o.profile;
  so.partial_scan_share = o.partial_scan_share;
  if (module == Module::zoom) {
    const ZoomOptions zoom;
    so.profile_size = zoom.profile_size;
    so.heatmap_size = zoom.heatmap_size;
    so.zoom_radius = zoom.radius;
  }
  const std::vector<int> validation_mirror = module == Module::zoom ? std::vector<int>{0, 1} : mirror_joints(layout);
  const double validation_unit = module == Module::zoom ? so.zoom_radius : 1.0;

  nn::BackboneOptions bo;
  bo.in_channels = module_input_channels(module, layout);
  bo.out_channels = module_output_channels(module, layout);
  nn::Backbone model(bo);
  std::filesystem::create_directories(o.output);
  const auto weights = o.output / (o.module + ".safetensors"), opt_path = o.output / (o.module + ".opt.pt");
  const auto state_path = o.output / (o.module + ".json"), log_path = o.output / (o.module + "_log.csv");
  const auto raw_path = o.output / (o.module + ".raw.safetensors");
  torch::optim::Adam optimizer(model->parameters(), torch::optim::AdamOptions(o.learning_rate));
  std::int64_t step = 0;
  double wall = 0;
  const bool resuming = o.resume && std::filesystem::exists(weights);
  std::string init_from = resuming ? "" : o.init.string();
  const std::vector<std::string> outputs = module_output_names(module, layout);
  if (!resuming && !o.init.empty()) warm_start(model, o.init, o, outputs);
  if (resuming) {
    try {
      // a run with a weight average saved the optimised weights in the raw file
      nn::load_module_weights(*model, std::filesystem::exists(raw_path) ? raw_path : weights);
      // shipped models may come without their Adam state (to keep models/ small): Adam restarts
      if (std::filesystem::exists(opt_path)) torch::load(optimizer, opt_path.string());
      else std::fprintf(stderr, "%s: no optimizer state; Adam starts afresh\n", opt_path.string().c_str());
    } catch (const c10::Error& e) {
      throw InputError(opt_path.string(), "cannot resume from this optimizer state: " + std::string(e.what()).substr(0, 200));
    }
    const ModelDescription trained = read_model_description(state_path);
    step = trained.step;
    wall = trained.wall_seconds;
    if (trained.sigma > 0 && trained.sigma != o.sigma) {
      const std::string sigma = nlohmann::json(trained.sigma).dump();
      throw InputError(state_path.string(), "trained with sigma " + sigma + "; resume with --sigma " + sigma);
    }
    if (trained.profile != profile_variant_name(o.profile))
      throw InputError(state_path.string(), "trained on the " + trained.profile + " input images; resume with --profile " + trained.profile);
    if (!trained.outputs.empty() && trained.outputs != outputs)
      throw InputError(state_path.string(), "trained for another joint layout; start a new run from it with --init");
    init_from = trained.init;
  }
  model->to(device);
  nn::to_channels_last(*model);
  // the weight average starts from the saved average when resuming one, else from the model
  nn::Backbone average{nullptr};
  if (o.ema > 0) {
    average = nn::Backbone(bo);
    if (resuming && std::filesystem::exists(raw_path)) nn::load_module_weights(*average, weights);
    else copy_parameters(*model, *average);
    average->to(device);
    nn::to_channels_last(*average);
  }
  nn::Backbone& shipped = o.ema > 0 ? average : model;

  Batch val;
  for (int i = 0; i < o.validation_shapes; ++i)
    val.push_back(make_net_sample(module, source.get(), layout, ShapeSource::shape_seed(o.validation_seed, std::size_t(i)), so));

  const bool new_log = !(resuming && std::filesystem::exists(log_path));
  if (!new_log) drop_log_rows_after(log_path, step);  // an interrupted run's rows past its checkpoint
  std::ofstream log(log_path, new_log ? std::ios::trunc : std::ios::app);
  if (new_log) log << "step,loss,aux_loss,samples_per_s,val_loss,val_joint_error,val_count_accuracy\n";

  auto save = [&] {
    nn::save_module_weights(*shipped, weights);
    if (o.ema > 0) nn::save_module_weights(*model, raw_path);
    else std::filesystem::remove(raw_path);  // a resumed run without the average: none is stale
    torch::save(optimizer, (opt_path.string() + ".tmp"));
    std::filesystem::rename(opt_path.string() + ".tmp", opt_path);
    nlohmann::json st = {{"category", category_name(o.category)}, {"module", o.module}, {"step", step},
                         {"batch", o.batch}, {"learning_rate", o.learning_rate}, {"learning_rate_final", o.lr_final},
                         {"lr_decay_start", o.lr_decay_start}, {"foreground_weight", o.foreground_weight}, {"seed", o.seed},
                         {"widths", bo.widths}, {"in_channels", bo.in_channels}, {"out_channels", bo.out_channels}, {"wall_seconds", wall},
                         {"heatmap_size", so.heatmap_size}, {"profile_size", so.profile_size}, {"sigma", so.sigma},
                         {"profile", profile_variant_name(so.profile)}, {"ema", o.ema},
                         {"partial_scan_share", so.partial_scan_share}};
    ShapeSourceOptions shapes = o.shapes;
    for (const ShapeShare& s : shape_shares(shapes)) st[s.name] = *s.value;
    if (!outputs.empty()) st["outputs"] = outputs;
    if (module == Module::zoom) st["zoom_radius"] = so.zoom_radius;
    if (!init_from.empty()) st["init"] = init_from;
    std::ofstream(state_path.string() + ".tmp") << st.dump(2) << "\n";
    std::filesystem::rename(state_path.string() + ".tmp", state_path);
  };

  TrainSummary summary;
  BatchQueue queue({module, source.get(), &layout, o.seed, o.batch, so}, step);
  const auto t0 = std::chrono::steady_clock::now();
  double since = 0, loss_avg = 0;
  const std::int64_t first = step;
  auto t_last = t0;
  while (step < o.steps) {
    const Batch b = queue.pop();
    const torch::Tensor x = inputs_of(b).to(device);
    const auto [out, aux] = model->forward(x);
    // the targets in the outputs' memory format (channels last): mixed formats make every
    // element-wise op of the loss take a slow strided path
    torch::Tensor y = targets_of(b).to(device).contiguous(out.suggest_memory_format());
    if (!mirror.empty()) {
      // left and right are a matter of labelling: each sample is compared with whichever of its
      // labelling and the mirrored one fits the output better (decided at half resolution)
      torch::NoGradGuard choose;
      const torch::Tensor ym = mirrored_targets_of(b, mirror).to(device).contiguous(out.suggest_memory_format());
      const torch::Tensor a = per_sample_loss(aux, torch::avg_pool2d(y, 2), o.foreground_weight);
      const torch::Tensor m = per_sample_loss(aux, torch::avg_pool2d(ym, 2), o.foreground_weight);
      y = torch::where((m < a).view({-1, 1, 1, 1}), ym, y).contiguous(out.suggest_memory_format());
    }
    const torch::Tensor loss = heatmap_loss(out, y, o.foreground_weight);
    const torch::Tensor y2 = torch::avg_pool2d(y, 2);
    const torch::Tensor aux_loss = heatmap_loss(aux, y2, o.foreground_weight);
    optimizer.zero_grad();
    (loss + 0.5 * aux_loss).backward();
    // every step takes its rate from the schedule (a resumed Adam state's own rate included)
    const double lr = scheduled_learning_rate(schedule, step + 1);
    for (auto& group : optimizer.param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
    optimizer.step();
    if (o.ema > 0) blend_parameters(*model, *average, o.ema);
    ++step;
    const double l = loss.item<double>();
    if (step == first + 1) summary.first_loss = l;
    loss_avg = step == first + 1 ? l : 0.98 * loss_avg + 0.02 * l;
    summary.last_loss = loss_avg;
    const auto now = std::chrono::steady_clock::now();
    since += std::chrono::duration<double>(now - t_last).count();
    t_last = now;
    const double rate = (step - first) * o.batch / std::chrono::duration<double>(now - t0).count();
    if (o.progress) {
      const int width = 30, fill = int(width * step / o.steps);
      std::fprintf(stderr, "\rtrain %s %s [%s%s] %lld/%lld loss %.3e lr %.1e %.1f samples/s ", category_name(o.category),
                   o.module.c_str(), std::string(fill, '#').c_str(), std::string(width - fill, '.').c_str(),
                   (long long)step, (long long)o.steps, loss_avg, lr, rate);
    }
    const bool do_val = step % o.validate_every == 0 || step == o.steps;
    Validation v;
    if (do_val) {
      v = validate(shipped, val, device, validation_mirror, sample_heatmaps(so).frame, validation_unit);
      summary.val_loss = v.loss, summary.val_joint_error = v.joint_error, summary.val_count_accuracy = v.count_accuracy;
      if (o.progress)
        std::fprintf(stderr, "\n  step %lld: val loss %.3e, joint error %.2f, joint counts %.1f%% right\n", (long long)step,
                     v.loss, v.joint_error, 100 * v.count_accuracy);
    }
    if (step % 20 == 0 || do_val) {
      log << step << "," << l << "," << aux_loss.item<double>() << "," << rate << ",";
      if (do_val) log << v.loss << "," << v.joint_error << "," << v.count_accuracy;
      else log << ",,";
      log << "\n" << std::flush;
    }
    if (step % o.checkpoint_every == 0 || step == o.steps) {
      wall += since;
      since = 0;
      save();
    }
  }
  if (o.progress) std::fputc('\n', stderr);
  summary.steps = step;
  summary.seconds = wall;
  return summary;
}

}  // namespace supple
