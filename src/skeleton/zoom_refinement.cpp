#include "skeleton/zoom_refinement.h"

#include <algorithm>

#include "category/category_layout.h"
#include "heatmap/joint_heatmap.h"
#include "profile/profile_grid.h"
#include "skeleton/skeleton_assembly.h"

namespace supple {

int refine_in_zoom_views(Skeleton& skeleton, const Mesh& mesh, const ZoomModel& model, const ZoomRefineOptions& o) {
  const std::optional<Category> category = find_category(skeleton.category);
  if (!category || !model.maps) return 0;
  const auto places = [&](const std::string& name) { return std::find(o.joints.begin(), o.joints.end(), name) != o.joints.end(); };
  std::vector<std::array<int, 2>> pairs;
  for (const ZoomGroup& g : zoom_groups(*category)) {
    const int j = skeleton.find_joint(g.joint), c = skeleton.find_joint(g.child);
    if (j >= 0 && c >= 0 && (places(g.joint) || places(g.child))) pairs.push_back({j, c});
  }
  if (pairs.empty()) return 0;
  std::vector<Vec3> start;
  for (const Joint& j : skeleton.joints) start.push_back(j.pos);
  for (int round = 0; round < o.rounds; ++round) {
    std::vector<ZoomView> views;
    std::vector<ImageStack> images;
    for (const auto& [j, c] : pairs) {
      views.push_back(zoom_view(mesh, skeleton.joints[std::size_t(j)].pos, model.view.radius));
      images.push_back(zoom_profile(views.back(), model.view));
    }
    const std::vector<ImageStack> maps = model.maps(images);
    for (std::size_t k = 0; k < pairs.size(); ++k)
      for (int g = 0; g < 2; ++g) {
        const std::size_t joint = std::size_t(pairs[k][std::size_t(g)]);
        if (!places(skeleton.joints[joint].name)) continue;
        const Vec3 p = views[k].to_canonical(to_cartesian(parse_joint(channel_group(maps[k], g)).position));
        if ((p - start[joint]).norm() <= o.max_move) skeleton.joints[joint].pos = p;
      }
  }
  int moved = 0;
  for (std::size_t j = 0; j < start.size(); ++j) moved += skeleton.joints[j].pos != start[j];
  return moved;
}

}  // namespace supple
