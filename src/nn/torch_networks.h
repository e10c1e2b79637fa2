#pragma once
// The trained modules: the recurrent set behind the AssemblyNetworks interface, and the one-pass
// joints module. Loads <module>.safetensors (weights) with its <module>.json (architecture) from model directories
// written by `supple train`, and runs them on the CPU (or CUDA when present) in inference mode.
#include <filesystem>
#include <memory>

#include "category/category_layout.h"
#include "profile/spherical_profile.h"
#include "skeleton/skeleton_assembly.h"
#include "skeleton/zoom_refinement.h"

namespace supple::nn {

class TorchAssemblyNetworks : public AssemblyNetworks {
 public:
  /// category_dir holds locnet, filter and mounter; eraser_dir holds the universal eraser.
  /// Throws InputError naming the first missing or unreadable model file, or one trained on
  /// other input images than the eraser (ProfileVariant).
  TorchAssemblyNetworks(const std::filesystem::path& category_dir, const std::filesystem::path& eraser_dir,
                        const CategoryLayout& layout);
  ~TorchAssemblyNetworks() override;

  ImageStack locate(const ImageStack& profile) override;
  std::vector<ImageStack> erase(const std::vector<ImageStack>& joint, const std::vector<ImageStack>& remaining) override;
  std::vector<ImageStack> filter(const std::vector<ImageStack>& previous, const std::vector<ImageStack>& remaining,
                                 const ImageStack& profile) override;
  ImageStack mount(int branch, const ImageStack& branch_map_plus_profile, const std::vector<ImageStack>& others) override;
  /// The input images the modules were trained on: inputs must be converted the same way.
  ProfileVariant profile_variant() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The one-pass joints module: profile [3, Hb, Wb] -> one heatmap per layout joint [3 J, Hb, Wb].
class TorchJointNetwork {
 public:
  /// category_dir holds joints.safetensors and joints.json. Throws InputError naming a missing or unfit file.
  TorchJointNetwork(const std::filesystem::path& category_dir, const CategoryLayout& layout);
  ~TorchJointNetwork();
  ImageStack joint_maps(const ImageStack& profile);
  /// The input images the module was trained on: its inputs must be converted the same way.
  ProfileVariant profile_variant() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The zoom module: a view's images [3, h, h] -> the maps of its joint and child [6, h, h]
/// (skeleton/zoom_refinement.h), with the view size and radius its record names.
class TorchZoomNetwork {
 public:
  /// category_dir holds zoom.safetensors and zoom.json. Throws InputError naming a missing or
  /// unfit file (one without the views' radius and sizes, or trained on other images).
  explicit TorchZoomNetwork(const std::filesystem::path& category_dir);
  ~TorchZoomNetwork();
  std::vector<ImageStack> maps(const std::vector<ImageStack>& images);
  const ZoomOptions& view() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace supple::nn
