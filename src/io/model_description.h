#pragma once
// The architecture record `<module>.json` that `supple train` writes beside each model's weights
// (`<module>.safetensors`): channel counts and the backbone's widths (stem, then 5 encoder levels).
// Read before any tensor is built, so a corrupt record fails here with a clear error instead of
// allocating from unchecked numbers.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace supple {

struct ModelDescription {
  int in_channels = 3;
  int out_channels = 3;
  std::vector<int> widths;  ///< 6 entries, each in [1, kMaxModelWidth]
  std::int64_t step = 0;    ///< optimisation steps trained (0 when absent)
  /// The SUPPLE variant the inputs were converted with (profile/spherical_profile.h,
  /// profile_variant_name); "standard" when absent.
  std::string profile = "standard";
  std::string category;  ///< the category trained for (category_name); empty when absent
  std::string module;    ///< locnet | eraser | filter | mounter | joints; empty when absent
  /// What each group of 3 output channels maps, in order: the joint names for `joints`, the
  /// branch names for `locnet` (category/category_layout.h); empty when absent.
  std::vector<std::string> outputs;
  double wall_seconds = 0;  ///< training wall time so far, s (0 when absent)
  double sigma = 0;         ///< heatmap sigma trained with, heatmap pixels (0 when absent)
  std::string init;         ///< the weights training started from (`--init`); empty when absent
  int heatmap_size = 0;     ///< Hb = Wb trained at, pixels (0 when absent)
  int profile_size = 0;     ///< Ha = Wa the inputs were converted at before pooling (0 when absent)
  double zoom_radius = 0;   ///< zoom module: its views' radius, canonical units (0 when absent)
};

constexpr int kMaxModelWidth = 1024;     ///< widest layer a model file may ask for
constexpr int kMaxModelChannels = 4096;  ///< most input or output channels
constexpr int kMaxModelImageSize = 4096; ///< largest heatmap or profile size

/// Throws InputError naming the file for: a missing file, invalid JSON, missing or mistyped
/// fields, widths that are not 6 integers in [1, kMaxModelWidth], channels outside
/// [1, kMaxModelChannels], a negative step, a "profile", "category", "module" or "init" that is
/// not a string, "outputs" that are not strings or not one per 3 output channels, a negative
/// "wall_seconds", a "sigma" or "zoom_radius" that is not positive, a "heatmap_size" or
/// "profile_size" outside [1, kMaxModelImageSize] or a profile size that is no multiple of the
/// heatmap size.
ModelDescription read_model_description(const std::filesystem::path& path);

/// The same from JSON text; `name` is used in error messages.
ModelDescription parse_model_description(const std::string& text, const std::string& name);

}  // namespace supple
