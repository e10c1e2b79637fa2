#pragma once
// MakeHuman clothes proxies (../shared/makehuman/clothes/*/*.mhclo with their .obj meshes):
// suits, shoes and hats fitted to the base mesh. Each proxy vertex is the weighted sum of three
// base vertices plus an offset (MakeHuman's units, decimetres, scaled per axis by the ratio of a
// listed pair of base vertices' distance to its reference value); each proxy lists the base
// vertices it hides. Fitting to a posed body carries the offset in the frame of its three
// reference vertices, so clothes follow bent limbs and grown heads.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace supple {

struct ClothesProxy {
  /// How one proxy vertex hangs on the base mesh.
  struct Anchor {
    std::array<int, 3> vertex{};  ///< base vertices (all three the same for a rigid anchor)
    std::array<double, 3> weight{};
    Vec3 offset = Vec3::Zero();   ///< unscaled, MakeHuman's axes
  };
  /// Per axis: the base vertices whose distance along the axis, over `reference`, scales offsets.
  struct AxisScale {
    int a = 0, b = 0;
    double reference = 1;
  };
  std::string name;  ///< the .mhclo file's stem
  std::vector<Anchor> anchors;  ///< one per vertex of the proxy mesh
  std::array<AxisScale, 3> scale{};
  std::vector<Triangle> faces;  ///< triangulated, indexing anchors
  std::vector<int> hidden;      ///< base vertices under the proxy (MakeHuman's delete_verts)
  /// "suit", "shoes" or "hat", from the directory's name (shoes*, fedora* or hat*, else suit).
  std::string kind;
};

/// Every proxy under `dir` (one directory per item). Throws InputError naming the file for a
/// malformed .mhclo or .obj, or a vertex index at or above `base_vertices`.
std::vector<ClothesProxy> load_clothes(const std::filesystem::path& dir, std::size_t base_vertices);

/// The proxy's vertices on a body: `rest` are the base vertices of its unposed shape (for the
/// offsets' scale and frames), `posed` the same vertices posed (and grown); same size.
std::vector<Vec3> fit_clothes(const ClothesProxy& proxy, const std::vector<Vec3>& rest, const std::vector<Vec3>& posed);

}  // namespace supple
