#pragma once
// Projection coverage ratio PCR (paper 5.3, Table 6): recovered points S_A against as many
// Poisson-disk samples S_M of the surface; a sample is covered when some recovered point lies
// within `radius` of it. All in canonical units.
#include <cstdint>
#include <vector>

#include "core/mesh.h"

namespace supple {

struct CoverageOptions {
  double radius = 1e-3;
  std::uint64_t seed = 7;
};

/// Fraction in [0, 1] of |recovered| Poisson-disk samples of `canonical` that are covered.
/// Returns 0 for an empty point set.
double coverage_ratio(const Mesh& canonical, const std::vector<Vec3>& recovered, const CoverageOptions& options = {});

}  // namespace supple
