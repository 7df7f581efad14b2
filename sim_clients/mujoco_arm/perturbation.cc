#include "sim_clients/mujoco_arm/perturbation.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace anyact::sim::arm {

Perturbation::Perturbation(const PerturbationParams& params)
    : params_(params), rng_(params.seed ^ 0x9e3779b97f4a7c15ull) {
  if (!(params.share >= 0 && params.share <= 0.5)) {
    throw core::ConfigError("perturbation", "share", std::to_string(params.share),
                            "must be in 0..0.5");
  }
  if (params.min_steps < 1 || params.max_steps < params.min_steps) {
    throw core::ConfigError(
        "perturbation", "steps",
        std::to_string(params.min_steps) + ".." + std::to_string(params.max_steps),
        "must be 1 <= min <= max");
  }
}

double Perturbation::Uniform() {
  // SplitMix64: small, seedable, and the same on every platform.
  uint64_t z = (rng_ += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

std::vector<double> Perturbation::Apply(const std::vector<double>& command, bool* perturbed) {
  *perturbed = false;
  if (params_.share <= 0 || command.size() < 2) return command;
  const size_t motion = command.size() - 1;
  if (left_ == 0 && rest_) {
    rest_ = false;  // one free step between excursions, so each is one offset of its own length
    return command;
  }
  if (left_ == 0) {
    // Starting with probability q per free step gives share = q L / (1 + q L) for mean length L.
    const double mean = 0.5 * (params_.min_steps + params_.max_steps);
    const double q = params_.share / ((1 - params_.share) * mean);
    if (Uniform() < q) {
      left_ = params_.min_steps +
              static_cast<int>(Uniform() * (params_.max_steps - params_.min_steps + 1));
      // A direction uniform on the sphere: normalised Gaussian draws (Box-Muller).
      offset_.assign(motion, 0);
      double norm = 0;
      for (double& v : offset_) {
        const double u1 = std::max(Uniform(), 1e-12), u2 = Uniform();
        v = std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
        norm += v * v;
      }
      norm = std::sqrt(std::max(norm, 1e-12));
      for (double& v : offset_) v *= params_.magnitude / norm;
    }
  }
  if (left_ == 0) return command;
  rest_ = --left_ == 0;
  *perturbed = true;
  std::vector<double> out = command;
  for (size_t i = 0; i < motion; ++i) out[i] = std::clamp(command[i] + offset_[i], -1.0, 1.0);
  return out;
}

}  // namespace anyact::sim::arm
