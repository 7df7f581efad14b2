// The recovery excursions: the share of perturbed steps is what was asked, the gripper is never
// touched, the offset's norm is the magnitude, the seed fixes the draws, and share 0 is the
// identity.

#include <cmath>

#include <gtest/gtest.h>

#include "core/error.h"
#include "sim_clients/mujoco_arm/perturbation.h"

namespace anyact::sim::arm {
namespace {

std::vector<std::vector<double>> Excursions(const PerturbationParams& p, int steps,
                                            int* perturbed) {
  Perturbation perturb(p);
  std::vector<std::vector<double>> out;
  *perturbed = 0;
  for (int i = 0; i < steps; ++i) {
    bool on = false;
    out.push_back(perturb.Apply({0.1, -0.2, 0.0, 0.0, 0.0, 0.0, 1.0}, &on));
    *perturbed += on ? 1 : 0;
  }
  return out;
}

TEST(PerturbationTest, PerturbsTheAskedShareAndNeverTheGripper) {
  for (const double share : {0.05, 0.15, 0.3}) {
    PerturbationParams p;
    p.share = share;
    p.seed = 5;
    int perturbed = 0;
    const auto out = Excursions(p, 20000, &perturbed);
    EXPECT_NEAR(perturbed / 20000.0, share, 0.02) << share;
    for (const auto& a : out) EXPECT_EQ(a.back(), 1.0);
  }
}

TEST(PerturbationTest, AnOffsetHasTheMagnitudeAndLastsItsExcursion) {
  PerturbationParams p;
  p.share = 0.2;
  p.magnitude = 0.25;
  p.seed = 9;
  Perturbation perturb(p);
  const std::vector<double> command = {0, 0, 0, 0, 0, 0, -1};
  int run = 0;
  std::vector<double> first;
  for (int i = 0; i < 5000; ++i) {
    bool on = false;
    const std::vector<double> a = perturb.Apply(command, &on);
    if (!on) {
      EXPECT_EQ(a, command);
      if (run > 0) {
        EXPECT_GE(run, p.min_steps);
        EXPECT_LE(run, p.max_steps);
      }
      run = 0;
      continue;
    }
    double norm = 0;
    for (size_t k = 0; k + 1 < a.size(); ++k) norm += a[k] * a[k];
    EXPECT_NEAR(std::sqrt(norm), 0.25, 1e-9);
    if (run == 0) first = a;
    EXPECT_EQ(a, first);  // one offset over the whole excursion
    ++run;
  }
}

TEST(PerturbationTest, TheSeedFixesTheDrawsAndShareZeroIsTheIdentity) {
  PerturbationParams p;
  p.share = 0.15;
  p.seed = 1;
  int n1 = 0, n2 = 0, n3 = 0;
  const auto one = Excursions(p, 500, &n1);
  EXPECT_EQ(one, Excursions(p, 500, &n2));
  p.seed = 2;
  EXPECT_NE(one, Excursions(p, 500, &n3));
  p.share = 0;
  int none = 0;
  for (const auto& a : Excursions(p, 500, &none)) {
    EXPECT_EQ(a, (std::vector<double>{0.1, -0.2, 0.0, 0.0, 0.0, 0.0, 1.0}));
  }
  EXPECT_EQ(none, 0);
}

TEST(PerturbationTest, RefusesAShareOutOfRange) {
  PerturbationParams p;
  p.share = 0.7;
  EXPECT_THROW(Perturbation{p}, core::ConfigError);
  p.share = -0.1;
  EXPECT_THROW(Perturbation{p}, core::ConfigError);
}

}  // namespace
}  // namespace anyact::sim::arm
