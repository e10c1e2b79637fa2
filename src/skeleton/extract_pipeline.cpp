#include "skeleton/extract_pipeline.h"

#include <chrono>

#include "profile/image_pooling.h"
#include "profile/spherical_profile.h"

namespace supple {

ExtractResult extract_skeleton(const Mesh& mesh, const CategoryLayout& layout, AssemblyNetworks& nets,
                               const AssemblyOptions& options) {
  using clock = std::chrono::steady_clock;
  const auto ms = [](auto d) { return std::chrono::duration<double, std::milli>(d).count(); };
  const auto t0 = clock::now();
  ExtractResult r;
  r.frame = estimate_canonical_frame(mesh);
  r.profile = average_pool(convert_to_profile(to_canonical(mesh, r.frame)), 2);
  const auto t1 = clock::now();
  r.canonical = assemble_skeleton(r.profile, layout, nets, options, &r.trace);
  r.skeleton = r.canonical;
  for (Joint& j : r.skeleton.joints) j.pos = r.frame.to_input(j.pos);
  r.convert_ms = ms(t1 - t0);
  r.embed_ms = ms(clock::now() - t1);
  return r;
}

}  // namespace supple
