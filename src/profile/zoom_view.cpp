#include "profile/zoom_view.h"

#include "core/errors.h"
#include "profile/image_pooling.h"
#include "profile/spherical_profile.h"

namespace supple {

ZoomView zoom_view(const Mesh& canonical, const Vec3& centre, double radius) {
  SUPPLE_CHECK(radius > 0, "zoom_view: the radius must be positive");
  ZoomView v;
  v.centre = centre;
  v.radius = radius;
  const double r2 = radius * radius;
  std::vector<int> kept(canonical.num_vertices(), -1);
  std::vector<char> inside(canonical.num_vertices());
  for (std::size_t i = 0; i < canonical.num_vertices(); ++i) inside[i] = (canonical.vertices[i] - centre).squaredNorm() < r2;
  for (const Triangle& t : canonical.faces) {
    if (!inside[t[0]] || !inside[t[1]] || !inside[t[2]]) continue;
    Triangle f;
    for (int k = 0; k < 3; ++k) {
      int& id = kept[t[k]];
      if (id < 0) {
        id = int(v.mesh.vertices.size());
        v.mesh.vertices.push_back(v.to_view(canonical.vertices[t[k]]));
      }
      f[k] = id;
    }
    v.mesh.faces.push_back(f);
  }
  return v;
}

ImageStack zoom_profile(const ZoomView& view, const ZoomOptions& o) {
  SUPPLE_CHECK(o.heatmap_size > 0 && o.profile_size % o.heatmap_size == 0,
               "zoom_profile: the profile size must be a multiple of the heatmap size");
  ProfileOptions po;
  po.rows = po.cols = o.profile_size;
  return average_pool(convert_to_profile(view.mesh, po), o.profile_size / o.heatmap_size);
}

}  // namespace supple
