// A gripper pointing down sits at a half turn, where its axis-angle flips sign from one step to
// the next: the decoder's rotation matrix does not, and it is a proper rotation.

#include <gtest/gtest.h>

#include "learning/decoders/proprio_features.h"

namespace anyact::learning::decoders {
namespace {

TEST(ProprioFeaturesTest, AHalfTurnAndItsFlipGiveTheSameMatrix) {
  const double pi = 3.14159265358979;
  // (x, y, z, axis-angle, finger): pi about +x and pi about -x are one rotation.
  const torch::Tensor p = torch::tensor(
      {{0.1, 0.2, 0.3, pi, 0.0, 0.0, 0.04}, {0.1, 0.2, 0.3, -pi, 0.0, 0.0, 0.04}}, torch::kFloat);
  const torch::Tensor f = ProprioFeatures(p, 3);
  ASSERT_EQ(f.sizes(), (std::vector<int64_t>{2, 13}));
  EXPECT_EQ(ProprioFeatureDim(7, 3), 13);
  EXPECT_TRUE(torch::allclose(f[0], f[1], 1e-5, 1e-5)) << f;
  EXPECT_TRUE(torch::allclose(f[0].slice(0, 0, 3), p[0].slice(0, 0, 3)));
  EXPECT_FLOAT_EQ(f[0][12].item<float>(), 0.04f);
  // diag(1, -1, -1): a half turn about x.
  const torch::Tensor r = f[0].slice(0, 3, 12).view({3, 3});
  EXPECT_TRUE(torch::allclose(r, torch::diag(torch::tensor({1.f, -1.f, -1.f})), 1e-5, 1e-5)) << r;
}

TEST(ProprioFeaturesTest, SmallAndGeneralRotationsAreOrthonormal) {
  const torch::Tensor p = torch::tensor({{0.0, 0.0, 0.0}, {1e-7, 0.0, 0.0}, {0.3, -1.2, 2.0}});
  const torch::Tensor r = ProprioFeatures(p, 0).view({3, 3, 3});
  EXPECT_TRUE(torch::allclose(r[0], torch::eye(3)));
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(torch::allclose(torch::matmul(r[i], r[i].t()), torch::eye(3), 1e-5, 1e-5)) << i;
    EXPECT_NEAR(torch::det(r[i]).item<float>(), 1.0f, 1e-5);
  }
  EXPECT_TRUE(torch::equal(ProprioFeatures(p, -1), p)) << "no triple: the values as they are";
}

}  // namespace
}  // namespace anyact::learning::decoders
