#pragma once
// The learning rate of each optimisation step: constant, or held until a start step and then
// brought down to a final rate along a half cosine, reaching it at the last step. A function of
// the step alone, so a run interrupted and resumed with the same options follows the same curve.

#include <cstdint>

namespace supple {

struct LearningRateSchedule {
  double initial = 5e-4;           ///< rate up to decay_start
  double final_rate = -1;          ///< rate at end_step; negative: no decay (constant `initial`)
  std::int64_t decay_start = 0;    ///< last step at the initial rate
  std::int64_t end_step = 1;       ///< the run's last step (reaches final_rate)
};

/// Rate for optimisation step `step` (1-based: the step about to be taken). Constant when
/// final_rate < 0 or decay_start >= end_step; else initial up to decay_start, then
/// final + (initial - final) (1 + cos(pi t)) / 2 with t = (step - decay_start) / (end_step - decay_start),
/// and final_rate from end_step on.
double scheduled_learning_rate(const LearningRateSchedule& schedule, std::int64_t step);

}  // namespace supple
