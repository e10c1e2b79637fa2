#pragma once
// `supple train`: trains a SUPPLE module on shapes generated on the fly (a background data
// thread feeds a bounded queue), Adam on MSE with deep supervision, checkpoints and resume, a
// CSV log of losses and periodic validation on a fixed generated set. Modules: locnet, eraser
// (universal), filter, mounter (see train/training_sample.h).
// Uses CUDA when LibTorch sees a GPU.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "category/category_layout.h"
#include "heatmap/joint_heatmap.h"
#include "io/model_description.h"
#include "profile/spherical_profile.h"
#include "synth/shape_source.h"
#include "train/training_sample.h"

namespace supple {

struct TrainOptions {
  Category category = Category::body;
  std::string module = "locnet";     ///< locnet | eraser | filter | mounter | joints | zoom
  std::int64_t steps = 1000;           ///< total steps (a resumed run continues up to this)
  int batch = 8;
  double learning_rate = 5e-4;         ///< Adam's rate (up to lr_decay_start when decaying)
  double lr_final = -1;                ///< rate at `steps` along a half cosine from lr_decay_start (negative: constant rate)
  std::int64_t lr_decay_start = 0;     ///< last step at learning_rate (train/learning_rate_schedule.h)
  double foreground_weight = 0;        ///< MSE weight 1 + w * target: stresses the Gaussians over the empty background
  double sigma = HeatmapOptions{}.sigma;  ///< target Gaussians' standard deviation, heatmap pixels
  double partial_scan_share = kMinPartialScanShare;  ///< share of training shapes cut to one depth camera's view (train/training_sample.h)
  ProfileVariant profile = ProfileVariant::standard;  ///< the input images (the ablations of paper Tables 4 and 5)
  std::uint64_t seed = 1;              ///< training shapes: seeds drawn from this run seed
  std::uint64_t validation_seed = 0x56414c;  ///< a different run seed: disjoint shapes
  int validation_shapes = 32;
  int validate_every = 500;
  int checkpoint_every = 200;
  int net_threads = 1;                 ///< threads of the network's passes (the data thread comes on top)
  bool resume = false;                 ///< continue from <module>.safetensors (and <module>.opt.pt when present)
  std::filesystem::path init;          ///< a fresh run starts from this model's matching parameters (warm start)
  /// Decay per step of an exponential moving average of the weights (0: none). With it,
  /// <module>.safetensors and the validation hold the average, and <module>.raw.safetensors the
  /// optimised weights a resume continues from (with or without the average).
  double ema = 0;
  bool progress = true;
  std::filesystem::path output;        ///< directory: <module>.safetensors, <module>.opt.pt, <module>.json, <module>_log.csv (and <module>.raw.safetensors)
  std::filesystem::path makehuman = "../shared/makehuman";
  ShapeSourceOptions shapes;           ///< generator options of the training and validation shapes (chibi bodies, bushy tails)
};

struct TrainSummary {
  std::int64_t steps = 0;
  double last_loss = 0, first_loss = 0;
  double val_loss = 0, val_joint_error = 0, val_count_accuracy = 0;
  double seconds = 0;
};

/// Throws InvalidArgument for an unknown module, InputError for a missing data set or a
/// checkpoint that does not fit.
TrainSummary train(const TrainOptions& options);

/// Where a warm start (`--init`) from a saved model of the same category and module takes each
/// output channel of the new one (-1: none, it keeps its initialisation): by map name when the
/// saved record names its maps (`saved.outputs`), so a layout that gained, lost or reordered
/// joints keeps every map it still has; else channel for channel when the saved model has no
/// more channels (an earlier layout that gained maps at its end), and none when it has more.
/// `outputs`: the new model's map names, one per 3 output channels; `channels`: its count.
std::vector<int> warm_start_rows(const ModelDescription& saved, const std::vector<std::string>& outputs, int channels);

}  // namespace supple
