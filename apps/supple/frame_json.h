#pragma once
// transform.json: the canonical frame of a conversion, so any output maps back to input space.
#include <nlohmann/json.hpp>

#include "geometry/canonical_frame.h"

namespace supple::cli {

inline nlohmann::json matrix_json(const Mat3& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2)});
  return rows;
}

/// {"center": c, "axes": A (principal axes as columns), "radius": s, "lambda": Lambda,
///  "epsilon": eps, "rotation": Lambda A^T}; V_c = rotation (V - c) / ((1 + eps) s).
inline nlohmann::json frame_json(const CanonicalFrame& f) {
  return {{"center", {f.center.x(), f.center.y(), f.center.z()}},
          {"axes", matrix_json(f.axes)},
          {"radius", f.radius},
          {"lambda", matrix_json(f.lambda)},
          {"epsilon", f.epsilon},
          {"rotation", matrix_json(f.rotation())}};
}

}  // namespace supple::cli
