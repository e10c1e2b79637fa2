#pragma once
// A generated training or test shape: a surface and its exact skeleton in the category layout.
#include "category/category_layout.h"
#include "core/mesh.h"
#include "core/skeleton.h"

namespace supple {

struct GeneratedShape {
  Category category = Category::body;
  Mesh mesh;          ///< metres, +y up, +z front (before augmentation)
  Skeleton skeleton;  ///< joints in the category layout's order and names, same frame as mesh
};

}  // namespace supple
