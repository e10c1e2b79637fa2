#include "profile/profile_noise.h"

#include <algorithm>
#include <cmath>

#include "core/random.h"

namespace supple {

namespace {
/// Poisson sample (Knuth for small means, normal approximation above 60).
double poisson(Random& rng, double mean) {
  if (mean > 60) return std::max(0.0, std::round(mean + std::sqrt(mean) * rng.normal()));
  const double l = std::exp(-mean);
  double k = 0, p = 1;
  do {
    ++k;
    p *= rng.uniform();
  } while (p > l);
  return k - 1;
}
}  // namespace

void add_profile_noise(ImageStack& im, const ProfileNoiseOptions& o, std::uint64_t seed) {
  Random rng(seed ^ 0x6e6f6973ull);
  for (float& v : im.data) {
    if (v == 0) continue;
    double x = v;
    if (o.poisson > 0) {
      const double peak = 1.0 / (o.poisson * o.poisson);
      x = poisson(rng, x * peak) / peak;
    }
    if (o.gaussian > 0) x += o.gaussian * rng.normal();
    if (o.salt_pepper > 0 && rng.uniform() < o.salt_pepper) x = rng.uniform() < 0.5 ? 0.0 : rng.uniform();
    v = float(std::clamp(x, 0.0, 1.0));
  }
}

}  // namespace supple
