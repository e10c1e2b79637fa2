#pragma once
// Software renders of a mesh with its skeleton (no display needed): orthographic, z-buffered,
// Lambert-shaded grey surface, bones as lines and joints as dots coloured by branch.
#include <vector>

#include "core/mesh.h"
#include "core/rgb_image.h"
#include "core/skeleton.h"

namespace supple {

struct RenderView {
  Mat3 rotation = Mat3::Identity();  ///< world -> view; the view looks along -z, +y is up
};

/// Front view (looking along -z of the shape's frame) and side view (looking along +x).
RenderView front_view();
RenderView side_view();

struct RenderOptions {
  int size = 256;               ///< square picture, pixels
  double margin = 0.06;         ///< fraction of the picture left around the shape
};

/// Draws the mesh and skeleton into a size x size picture framed on the mesh's bounding box.
/// `branch_of_joint` (may be empty) picks each joint's colour.
RgbImage render_shape(const Mesh& mesh, const Skeleton& skeleton, const std::vector<int>& branch_of_joint,
                      const RenderView& view, const RenderOptions& options = {});

/// Pastes pictures into a grid with `columns` columns (all pictures the same size).
RgbImage contact_sheet(const std::vector<RgbImage>& pictures, int columns);

}  // namespace supple
