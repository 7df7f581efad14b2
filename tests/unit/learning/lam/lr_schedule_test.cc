// The lr schedule: warm-up, constant, cosine to its floor, a resumed step on the same curve.

#include "learning/lam/lr_schedule.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace anyact::learning::lam {
namespace {

TEST(LrScheduleTest, WarmsUpLinearlyThenHoldsWhenConstant) {
  const LrSchedule s{.base = 1e-3, .warmup = 100, .total = 1000, .kind = LrSchedule::kConstant};
  EXPECT_DOUBLE_EQ(s.At(1), 1e-5);
  EXPECT_DOUBLE_EQ(s.At(50), 5e-4);
  EXPECT_DOUBLE_EQ(s.At(100), 1e-3);
  EXPECT_DOUBLE_EQ(s.At(1000), 1e-3);
  EXPECT_DOUBLE_EQ(s.At(5000), 1e-3);  // past total: still the base rate
}

TEST(LrScheduleTest, CosineFallsMonotonicallyToItsFloorAndStaysThere) {
  const LrSchedule s{.base = 1e-3, .warmup = 100, .total = 1100, .kind = LrSchedule::kCosine};
  EXPECT_DOUBLE_EQ(s.At(50), 5e-4);       // warm-up as in constant
  EXPECT_DOUBLE_EQ(s.At(100), 1e-3);      // the peak
  EXPECT_NEAR(s.At(600), 5.5e-4, 1e-12);  // half way: the mean of base and floor
  EXPECT_NEAR(s.At(1100), 1e-4, 1e-12);   // the floor, final_fraction 0.1
  EXPECT_NEAR(s.At(3000), 1e-4, 1e-12);
  for (int64_t step = 101; step <= 1100; ++step) EXPECT_LT(s.At(step), s.At(step - 1)) << step;
}

TEST(LrScheduleTest, KindsByNameAndAnUnknownNameNamesTheFlag) {
  EXPECT_EQ(LrSchedule::KindFromName("constant", "--lr-schedule"), LrSchedule::kConstant);
  EXPECT_EQ(LrSchedule::KindFromName("cosine", "--lr-schedule"), LrSchedule::kCosine);
  try {
    LrSchedule::KindFromName("linear", "--lr-schedule");
    FAIL() << "no throw";
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--lr-schedule"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("linear"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace anyact::learning::lam
