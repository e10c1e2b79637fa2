#include "train/learning_rate_schedule.h"

#include <gtest/gtest.h>

#include <cmath>

namespace supple {
namespace {

TEST(LearningRateSchedule, ConstantWithoutAFinalRate) {
  const LearningRateSchedule s{3e-4, -1, 0, 1000};
  for (std::int64_t step : {1, 500, 1000, 5000}) EXPECT_DOUBLE_EQ(scheduled_learning_rate(s, step), 3e-4);
}

TEST(LearningRateSchedule, HoldsThenFollowsAHalfCosineToTheFinalRate) {
  const LearningRateSchedule s{4e-4, 1e-5, 1000, 3000};
  EXPECT_DOUBLE_EQ(scheduled_learning_rate(s, 1), 4e-4);
  EXPECT_DOUBLE_EQ(scheduled_learning_rate(s, 1000), 4e-4);
  // a quarter, half and three quarters of the way: the cosine's closed form
  EXPECT_NEAR(scheduled_learning_rate(s, 1500), 1e-5 + 3.9e-4 * (1 + std::cos(M_PI / 4)) / 2, 1e-15);
  EXPECT_NEAR(scheduled_learning_rate(s, 2000), (4e-4 + 1e-5) / 2, 1e-15);
  EXPECT_NEAR(scheduled_learning_rate(s, 2500), 1e-5 + 3.9e-4 * (1 - std::cos(M_PI / 4)) / 2, 1e-15);
  EXPECT_DOUBLE_EQ(scheduled_learning_rate(s, 3000), 1e-5);
  EXPECT_DOUBLE_EQ(scheduled_learning_rate(s, 4000), 1e-5);
  // never rises along the way
  for (std::int64_t step = 1001; step <= 3000; ++step)
    ASSERT_LE(scheduled_learning_rate(s, step), scheduled_learning_rate(s, step - 1)) << step;
}

TEST(LearningRateSchedule, ADecayThatStartsAtTheEndIsConstant) {
  const LearningRateSchedule s{2e-4, 1e-6, 3000, 3000};
  EXPECT_DOUBLE_EQ(scheduled_learning_rate(s, 3000), 2e-4);
}

}  // namespace
}  // namespace supple
