#pragma once
// Recovery in the demonstrations, in the spirit of DART: short excursions added to the expert's
// executed commands while its own (corrective) command is what the demo records. Without them a
// policy that drifts 2-3 cm is in states no demo ever visited.

#include <cstdint>
#include <vector>

namespace anyact::sim::arm {

struct PerturbationParams {
  double share = 0;         // of the steps inside an excursion, 0 (none) to 0.5
  double magnitude = 0.15;  // norm of the offset over the motion commands, in command units
  int min_steps = 3;        // length of one excursion
  int max_steps = 6;
  uint64_t seed = 0;
};

class Perturbation {
 public:
  explicit Perturbation(const PerturbationParams& params);

  // The command to execute for the expert's `command` (its last entry is the gripper, never
  // perturbed), and whether this step is inside an excursion. Offsets are clipped to [-1, 1].
  std::vector<double> Apply(const std::vector<double>& command, bool* perturbed);

 private:
  double Uniform();  // in [0, 1)

  PerturbationParams params_;
  uint64_t rng_;
  int left_ = 0;                // steps left in the current excursion
  bool rest_ = false;           // the last excursion just ended
  std::vector<double> offset_;  // of the current excursion
};

}  // namespace anyact::sim::arm
