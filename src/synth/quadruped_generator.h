#pragma once
// Quadrupeds from a parametric template: breed proportions sampled continuously between cat,
// dog, fox, wolf, deer and horse (body length, leg, neck, head and muzzle lengths, torso and limb
// thickness, ears, tail length and thickness), left/right asymmetry, and a pose within joint
// limits (the square stance of rigged assets, walking, sitting, lying, head up or down, straight
// or curled tails; hanging or curled-up tails on request). The surface is a smooth union of
// tapered capsules and ellipsoids around the skeleton, meshed by marching cubes, so every joint
// lies inside it. Skeleton: the 38-joint quadruped layout (ears included).
// Frame: metres, +y up, +z forward (head), +x the animal's left. Deterministic by seed.
#include <cstdint>

#include "synth/generated_shape.h"

namespace supple {

struct QuadrupedGeneratorOptions {
  double pose_strength = 1.0;       ///< scales every joint range (0: standing rest pose)
  double cells_per_length = 70;    ///< marching-cubes resolution: cells along the body length
  /// Fraction of animals with a bushy tail (a fox's brush: 1-1.4 times as long, swelling to
  /// 0.5-1.0 torso radii in its middle). Drawn from a random stream of their own, so the other
  /// animals do not change; 0 by default: the generated test sets hold none.
  double bushy_tail_share = 0;
  /// Fraction of stocky animals (a Shiba, a corgi, a bear cub or the stylised animals of game
  /// assets): legs 0.55-0.85 times as long, torso 1.15-1.45 times as thick and the legs 1.15-1.5
  /// times as thick again relative to it, head 1.15-1.5 times as large on a 0.6-0.9 times as long
  /// neck, muzzle 0.6-1 times. From a random stream of their own, like the bushy tails; 0 by
  /// default: the generated test sets hold none.
  double stocky_share = 0;
  /// Fraction of animals whose proportions go beyond the six breeds' mixes: each of the breed's
  /// twelve parameters (lengths, thicknesses, neck angle, ears, chest) times its own factor,
  /// log-uniform in [1/kVariedFactor, kVariedFactor], after the bushy tail and the stocky build.
  /// Own random stream, like the others; 0 by default.
  double varied_share = 0;
  /// Fraction of animals whose tail is carried as real breeds carry it: half of them hanging (a
  /// horse's or a resting wolf's: up 5-25 degrees at the root, then down through 60-110 degrees
  /// over the next two joints, nearly straight after), half curled up over the back (a Shiba's or
  /// a husky's: 30-50 degrees up at the root, 25-40 at each joint after). Own random stream,
  /// like the others; 0 by default.
  double tail_carriage_share = 0;
};

/// The largest factor of a varied animal's proportions (QuadrupedGeneratorOptions::varied_share).
constexpr double kVariedFactor = 1.45;

GeneratedShape generate_quadruped(std::uint64_t seed, const QuadrupedGeneratorOptions& options = {});

}  // namespace supple
