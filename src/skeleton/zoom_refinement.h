#pragma once
// A second, closer look at a skeleton's limb ends: a body's wrists with their hands, a hand's
// last finger joints, placed again from the zoom network's maps of the surface within a small
// ball about them (profile/zoom_view.h; the zoom module of train/training_sample.h). The whole
// shape's maps place a wrist to about a quarter of a pixel, which is about its own radius far
// from the centre; the view about it is twice as fine in rho and, near its centre, far finer
// across.
// Frame and units: canonical (1 = the bounding radius).
#include <functional>
#include <string>
#include <vector>

#include "category/category_layout.h"
#include "core/image_stack.h"
#include "core/mesh.h"
#include "core/skeleton.h"
#include "profile/zoom_view.h"

namespace supple {

/// What the zoom network provides (nn/torch_networks.h, TorchZoomNetwork).
struct ZoomModel {
  ZoomOptions view;  ///< the views it was trained on
  /// The views' images, each [3, view.heatmap_size, view.heatmap_size], to their maps, each
  /// [6, same]: the group's joint (channels 0-2) and its child (3-5), in the view's frame.
  std::function<std::vector<ImageStack>(const std::vector<ImageStack>& images)> maps;
};

/// Chosen on 120 validation-seed bodies with hair and clothes (`supple eval --models DIR`, CDJ /
/// IoU %; 1.96 / 65.97 without views), with the zoom model of step 12000: the wrists and hands
/// placed, last 1.905 / 69.62; the ankles and feet too 1.899 / 69.49 (the feet within their
/// bounds 147 -> 140 of 240); the wrists alone 1.929 / 67.47; before the label priors (chain
/// fractions, leaf reach) 1.920 / 69.25; two rounds 1.908 / 69.29. Step 20000: 1.886 / 70.87,
/// the wrists within their bounds 80 -> 150 of 240, the hands 150 -> 174; the shipped step 30000:
/// 1.878 / 71.81. Views centred on the elbows or feet placed them worse than the whole maps
/// (README "Method", zoom views). Hands (an unshipped 10000-step model, 120 validation hands,
/// 2.385 / 79.43 without views): the tips 2.369 / 79.52, and the third joints 2.346 / 80.20, and
/// the second 2.317 / 81.07 (zoom_placed_joints).
struct ZoomRefineOptions {
  /// Rounds of views, each centred on the places the last one gave.
  int rounds = 1;
  /// A joint the view would move further than this (canonical units) stays where it is.
  double max_move = 0.05;
  /// The joints it places (empty: the category's, zoom_placed_joints), by the views of
  /// zoom_looks.
  std::vector<std::string> joints;
};

/// The joints extraction places from zoom views: body the wrists and hands; hand the last three
/// joints of each finger (the thumb's last two).
std::vector<std::string> zoom_placed_joints(Category category);

/// A view extraction makes: a zoom group, and which of its two joints the view places.
struct ZoomLook {
  ZoomGroup group;
  bool place_joint = false, place_child = false;
};
/// The views for a category's zoom groups when `joints` are placed: each joint by the view
/// centred on it where the category has one, else by a view that sees it as the child; groups
/// that would place nothing are left out.
std::vector<ZoomLook> zoom_looks(Category category, const std::vector<std::string>& joints);

/// Each zoom group of the skeleton's category (category/category_layout.h, zoom_groups) whose
/// joint and child it holds: a view of `canonical_mesh` about the joint, both placed by the
/// model's maps (parse_joint). Nothing happens for other categories or an empty model. Returns
/// how many joints moved.
int refine_in_zoom_views(Skeleton& skeleton, const Mesh& canonical_mesh, const ZoomModel& model,
                         const ZoomRefineOptions& options = {});

}  // namespace supple
