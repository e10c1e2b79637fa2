#include "skeleton/extract_pipeline.h"

#include <chrono>

#include "profile/spherical_profile.h"

namespace supple {

namespace {
ImageStack pool2(const ImageStack& im) {
  ImageStack out(im.channels, im.rows / 2, im.cols / 2);
  for (int c = 0; c < im.channels; ++c)
    for (int i = 0; i < out.rows * 2; ++i)
      for (int j = 0; j < out.cols * 2; ++j) out.at(c, i / 2, j / 2) += 0.25f * im.at(c, i, j);
  return out;
}
}  // namespace

ExtractResult extract_skeleton(const Mesh& mesh, const CategoryLayout& layout, AssemblyNetworks& nets,
                               const AssemblyOptions& options) {
  using clock = std::chrono::steady_clock;
  const auto ms = [](auto d) { return std::chrono::duration<double, std::milli>(d).count(); };
  const auto t0 = clock::now();
  ExtractResult r;
  r.frame = estimate_canonical_frame(mesh);
  const ImageStack profile = pool2(convert_to_profile(to_canonical(mesh, r.frame)));
  const auto t1 = clock::now();
  r.skeleton = assemble_skeleton(profile, layout, nets, options);
  for (Joint& j : r.skeleton.joints) j.pos = r.frame.to_input(j.pos);
  r.convert_ms = ms(t1 - t0);
  r.embed_ms = ms(clock::now() - t1);
  return r;
}

}  // namespace supple
