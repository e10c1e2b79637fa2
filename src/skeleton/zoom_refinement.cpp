#include "skeleton/zoom_refinement.h"

#include <algorithm>

#include "category/category_layout.h"
#include "heatmap/joint_heatmap.h"
#include "profile/profile_grid.h"
#include "skeleton/skeleton_assembly.h"

namespace supple {

std::vector<std::string> zoom_placed_joints(Category c) {
  if (c == Category::body) return {"left_wrist", "right_wrist", "left_hand", "right_hand"};
  if (c == Category::hand)
    return {"thumb3", "thumb4", "index2", "index3", "index4", "middle2", "middle3", "middle4",
            "ring2",  "ring3",  "ring4",  "pinky2", "pinky3", "pinky4"};
  return {};
}

std::vector<ZoomLook> zoom_looks(Category c, const std::vector<std::string>& joints) {
  const std::vector<ZoomGroup> groups = zoom_groups(c);
  const auto listed = [&](const std::string& name) { return std::find(joints.begin(), joints.end(), name) != joints.end(); };
  const auto centred = [&](const std::string& name) {
    return std::any_of(groups.begin(), groups.end(), [&](const ZoomGroup& g) { return g.joint == name; });
  };
  std::vector<ZoomLook> looks;
  for (const ZoomGroup& g : groups) {
    const ZoomLook look{g, listed(g.joint), listed(g.child) && !centred(g.child)};
    if (look.place_joint || look.place_child) looks.push_back(look);
  }
  return looks;
}

int refine_in_zoom_views(Skeleton& skeleton, const Mesh& mesh, const ZoomModel& model, const ZoomRefineOptions& o) {
  const std::optional<Category> category = find_category(skeleton.category);
  if (!category || !model.maps) return 0;
  const std::vector<std::string> listed = o.joints.empty() ? zoom_placed_joints(*category) : o.joints;
  // each view: its centre joint and child (skeleton indices), and which of the two it places
  struct Look {
    int joint[2];
    bool place[2];
  };
  std::vector<Look> looks;
  for (const ZoomLook& z : zoom_looks(*category, listed)) {
    const int j = skeleton.find_joint(z.group.joint), c = skeleton.find_joint(z.group.child);
    if (j >= 0 && c >= 0) looks.push_back({{j, c}, {z.place_joint, z.place_child}});
  }
  if (looks.empty()) return 0;
  std::vector<Vec3> start;
  for (const Joint& j : skeleton.joints) start.push_back(j.pos);
  for (int round = 0; round < o.rounds; ++round) {
    std::vector<ZoomView> views;
    std::vector<ImageStack> images;
    for (const Look& look : looks) {
      views.push_back(zoom_view(mesh, skeleton.joints[std::size_t(look.joint[0])].pos, model.view.radius));
      images.push_back(zoom_profile(views.back(), model.view));
    }
    const std::vector<ImageStack> maps = model.maps(images);
    for (std::size_t k = 0; k < looks.size(); ++k)
      for (int g = 0; g < 2; ++g) {
        if (!looks[k].place[g]) continue;
        const std::size_t joint = std::size_t(looks[k].joint[g]);
        const Vec3 p = views[k].to_canonical(to_cartesian(parse_joint(channel_group(maps[k], g)).position));
        if ((p - start[joint]).norm() <= o.max_move) skeleton.joints[joint].pos = p;
      }
  }
  int moved = 0;
  for (std::size_t j = 0; j < start.size(); ++j) moved += skeleton.joints[j].pos != start[j];
  return moved;
}

}  // namespace supple
