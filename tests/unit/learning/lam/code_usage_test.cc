// Codebook usage: codes in use and perplexity from counts, merged windows, bad codes rejected.

#include "learning/lam/code_usage.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace anyact::learning::lam {
namespace {

TEST(CodeUsageTest, UniformUseHasPerplexityOfTheCodesUsedAndCollapseHasOne) {
  CodeUsage uniform(16);
  for (int c = 0; c < 8; ++c) uniform.Add(c, 5);
  EXPECT_EQ(uniform.InUse(), 8);
  EXPECT_EQ(uniform.Total(), 40);
  EXPECT_NEAR(uniform.Perplexity(), 8.0, 1e-9);
  CodeUsage collapsed(16);
  collapsed.Add(3, 100);
  EXPECT_EQ(collapsed.InUse(), 1);
  EXPECT_NEAR(collapsed.Perplexity(), 1.0, 1e-12);
  EXPECT_EQ(CodeUsage(16).Perplexity(), 0.0);
  EXPECT_EQ(CodeUsage(16).InUse(), 0);
}

TEST(CodeUsageTest, MergingAddsCountsAndSkewLowersPerplexity) {
  CodeUsage a(4), b(4);
  a.Add(0, 3);
  b.Add(1, 1);
  a.Merge(b);
  EXPECT_EQ(a.counts(), (std::vector<int64_t>{3, 1, 0, 0}));
  // exp(H) for p = (3/4, 1/4): between 1 and 2.
  const double h = -(0.75 * std::log(0.75) + 0.25 * std::log(0.25));
  EXPECT_NEAR(a.Perplexity(), std::exp(h), 1e-12);
  EXPECT_THROW(a.Add(-1), std::invalid_argument);
}

}  // namespace
}  // namespace anyact::learning::lam
