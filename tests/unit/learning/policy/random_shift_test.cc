// The random shift keeps the size, moves each frame by at most `pad` pixels, and repeats the
// edge pixels into the uncovered border rather than inventing zeros.

#include <cstdlib>
#include <set>
#include <utility>

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "learning/policy/random_shift.h"

namespace anyact::learning::policy {
namespace {

// 1 x 1 x 8 x 8 with value 10 * row + column, so a crop tells its offset.
torch::Tensor Ramp(int64_t batch) {
  const torch::Tensor r = torch::arange(8).unsqueeze(1) * 10 + torch::arange(8).unsqueeze(0);
  return r.to(torch::kFloat).view({1, 1, 8, 8}).repeat({batch, 3, 1, 1});
}

TEST(RandomShiftTest, ZeroPadIsIdentity) {
  const torch::Tensor x = Ramp(2);
  EXPECT_TRUE(torch::equal(RandomShift(x, 0), x));
}

TEST(RandomShiftTest, EachFrameIsTheInputShiftedWithinPad) {
  torch::manual_seed(3);
  const int64_t pad = 2;
  const torch::Tensor x = Ramp(64), y = RandomShift(x, pad);
  ASSERT_EQ(y.sizes(), x.sizes());
  std::set<std::pair<int64_t, int64_t>> seen;
  for (int64_t i = 0; i < 64; ++i) {
    // The centre pixel (4, 4) moved to (4 + dy, 4 + dx): read the shift back from its value.
    const int64_t v = y[i][0][4][4].item<int64_t>();
    const int64_t dy = v / 10 - 4, dx = v % 10 - 4;
    ASSERT_LE(std::abs(dy), pad);
    ASSERT_LE(std::abs(dx), pad);
    seen.insert({dy, dx});
    // Every pixel is the input at the clamped, shifted position, in every channel.
    const torch::Tensor rows = (torch::arange(8) + dy).clamp(0, 7);
    const torch::Tensor cols = (torch::arange(8) + dx).clamp(0, 7);
    const torch::Tensor expected = x[i].index_select(1, rows).index_select(2, cols);
    ASSERT_TRUE(torch::equal(y[i], expected)) << "frame " << i;
  }
  EXPECT_GT(seen.size(), 10u);  // 25 possible shifts; 64 draws cover most of them
}

}  // namespace
}  // namespace anyact::learning::policy
