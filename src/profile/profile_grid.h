#pragma once
// Pixel grids of the three SUPPLE channels (DESIGN 3). Canonical frame, angles in radians.
//   channel 0 ray       P_r: rows phi,   cols theta, value rho of the outermost hit
//   channel 1 longitude P_s: rows rho,   cols phi,   value theta / pi nearest theta = pi/2
//   channel 2 latitude  P_c: rows theta, cols rho,   value phi / (2 pi) nearest phi = pi
// Pixel centres sit at (i + 0.5) / n of each coordinate's range; empty pixels hold 0.
#include <cmath>

#include "core/mesh.h"

namespace supple {

enum class ProfileChannel { ray = 0, longitude = 1, latitude = 2 };
inline const char* channel_name(ProfileChannel c) {
  return c == ProfileChannel::ray ? "ray" : c == ProfileChannel::longitude ? "longitude" : "latitude";
}

/// Spherical coordinates: rho = |p|, theta from +z in [0, pi], phi = atan2(y, x) in [0, 2 pi).
struct Spherical {
  double rho = 0, theta = 0, phi = 0;
};

inline Spherical to_spherical(const Vec3& p) {
  Spherical s;
  s.rho = p.norm();
  s.theta = std::atan2(std::hypot(p.x(), p.y()), p.z());
  s.phi = std::atan2(p.y(), p.x());
  if (s.phi < 0) s.phi += 2 * M_PI;
  if (s.phi >= 2 * M_PI) s.phi -= 2 * M_PI;
  return s;
}

inline Vec3 to_cartesian(const Spherical& s) {
  const double st = std::sin(s.theta);
  return Vec3(s.rho * st * std::cos(s.phi), s.rho * st * std::sin(s.phi), s.rho * std::cos(s.theta));
}

/// Continuous position of a point in channel c of a rows x cols grid: {x = column, y = row},
/// pixel i's centre at i (so a coordinate v of range R lands at v / R * n - 0.5).
struct PixelPosition {
  double x = 0, y = 0;
};
inline PixelPosition channel_pixel(ProfileChannel c, const Spherical& s, int rows, int cols) {
  const double rho = s.rho, theta = s.theta / M_PI, phi = s.phi / (2 * M_PI);
  const double col = c == ProfileChannel::ray ? theta : c == ProfileChannel::longitude ? phi : rho;
  const double row = c == ProfileChannel::ray ? phi : c == ProfileChannel::longitude ? rho : theta;
  return {col * cols - 0.5, row * rows - 0.5};
}

/// Centre of pixel i of n along a coordinate of range [0, extent].
inline double pixel_center(int i, int n, double extent) { return (i + 0.5) * extent / n; }

}  // namespace supple
