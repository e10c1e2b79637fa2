#pragma once
// One place that turns (category, seed) into a generated shape, for the generate and bench
// commands: MakeHuman bodies and hands, parametric quadrupeds.
#include <filesystem>
#include <memory>

#include "core/errors.h"
#include "synth/human_generator.h"
#include "synth/quadruped_generator.h"

namespace supple {

struct ShapeSourceOptions {
  double pose_strength = 1.0;  ///< scale of every joint range (0: rest pose)
  double stylised_share = HumanGeneratorOptions{}.stylised_share;  ///< bodies: share of stylised game characters
  double chibi_share = HumanGeneratorOptions{}.chibi_share;        ///< bodies: share of chibi characters
  double clothed_share = HumanGeneratorOptions{}.clothed_share;    ///< bodies: share wearing MakeHuman clothes
  double hair_share = HumanGeneratorOptions{}.hair_share;          ///< bodies: share with hair shells
  double splayed_share = HumanGeneratorOptions{}.splayed_share;    ///< hands: share splayed wide open
  double bushy_tail_share = QuadrupedGeneratorOptions{}.bushy_tail_share;  ///< quadrupeds: share of bushy tails
  double stocky_share = QuadrupedGeneratorOptions{}.stocky_share;          ///< quadrupeds: share of stocky animals
  double varied_share = QuadrupedGeneratorOptions{}.varied_share;          ///< quadrupeds and hands: share beyond the usual proportions
  double tail_carriage_share = QuadrupedGeneratorOptions{}.tail_carriage_share;  ///< quadrupeds: share of hanging or curled-up tails
};

class ShapeSource {
 public:
  explicit ShapeSource(Category category, const std::filesystem::path& makehuman, const ShapeSourceOptions& options = {})
      : category_(category) {
    quadruped_.pose_strength = options.pose_strength;
    quadruped_.bushy_tail_share = options.bushy_tail_share;
    quadruped_.stocky_share = options.stocky_share;
    quadruped_.varied_share = options.varied_share;
    quadruped_.tail_carriage_share = options.tail_carriage_share;
    if (category == Category::quadruped) return;
    if (!std::filesystem::exists(makehuman / "base.obj"))
      throw InputError(makehuman.string(), "MakeHuman data not found (set --makehuman DIR)");
    model_ = std::make_unique<MakeHumanModel>(MakeHumanModel::load(makehuman));
    HumanGeneratorOptions o;
    o.pose_strength = options.pose_strength;
    o.stylised_share = options.stylised_share;
    o.chibi_share = options.chibi_share;
    o.clothed_share = options.clothed_share;
    o.hair_share = options.hair_share;
    o.splayed_share = options.splayed_share;
    o.varied_share = options.varied_share;
    humans_ = std::make_unique<HumanGenerator>(*model_, o);
  }
  GeneratedShape operator()(std::uint64_t seed) const {
    switch (category_) {
      case Category::body: return humans_->body(seed);
      case Category::hand: return humans_->hand(seed);
      case Category::quadruped: return generate_quadruped(seed, quadruped_);
    }
    throw InvalidArgument("unknown category");
  }

  /// Seed of the i-th shape of a run (splitmix64 of the run seed and the index).
  static std::uint64_t shape_seed(std::uint64_t seed, std::size_t i) {
    std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + i + 1;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

 private:
  Category category_;
  std::unique_ptr<MakeHumanModel> model_;
  std::unique_ptr<HumanGenerator> humans_;
  QuadrupedGeneratorOptions quadruped_;
};

}  // namespace supple
