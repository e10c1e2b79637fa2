#include "train/learning_rate_schedule.h"

#include <algorithm>
#include <cmath>

namespace supple {

double scheduled_learning_rate(const LearningRateSchedule& s, std::int64_t step) {
  if (s.final_rate < 0 || s.decay_start >= s.end_step || step <= s.decay_start) return s.initial;
  const double t = std::min(1.0, double(step - s.decay_start) / double(s.end_step - s.decay_start));
  return s.final_rate + (s.initial - s.final_rate) * 0.5 * (1 + std::cos(M_PI * t));
}

}  // namespace supple
