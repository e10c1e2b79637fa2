#pragma once
// The check every "drawn apart" generator option shares: a share option (stocky, bushy tail,
// varied, chibi, hair, splayed) draws from its own random stream, so with the share at 0.5 the
// shapes it does not pick are exactly the plain generator's, and the ones it picks differ.
#include <gtest/gtest.h>

#include <cstdint>

#include "synth/generated_shape.h"

namespace supple::test {

/// For seeds 1..`seeds`: generates `plain(seed)` and `drawn(seed)`; where their vertices are
/// equal the seed counts as left alone, otherwise `check(plain_shape, drawn_shape, seed)` runs on
/// the pair. Expects at least two seeds of each kind.
template <class Plain, class Drawn, class Check>
void expect_drawn_apart(std::uint64_t seeds, const Plain& plain, const Drawn& drawn, const Check& check) {
  int same = 0, changed = 0;
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    const GeneratedShape a = plain(seed), b = drawn(seed);
    if (a.mesh.vertices == b.mesh.vertices) {
      ++same;
      continue;
    }
    ++changed;
    check(a, b, seed);
  }
  EXPECT_GE(same, 2);
  EXPECT_GE(changed, 2);
}

}  // namespace supple::test
