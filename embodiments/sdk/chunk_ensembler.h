#pragma once
// Temporal ensembling of overlapping action chunks (ACT; UniVLA executes with weights exp(-0.1 i),
// i the age of the chunk in steps, newest chunk i = 0). A chunk decoded at step s covers steps
// s..s+chunk_size-1; the action for step t is the weighted mean of every stored chunk's row for t.
// Discrete actions (navigation) take the weighted vote instead of the mean (per action column,
// values rounded to integer ids; ties go to the newest chunk's id). Two-state columns (a gripper,
// spec.yaml `binary: true`) snap the mean to the nearer of low and high, as LIBERO's evaluations
// binarise the gripper after ensembling. Pure logic: no clocks.

#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "embodiments/sdk/decoder.h"
#include "embodiments/sdk/embodiment_spec.h"

namespace anyact::embodiments::sdk {

struct EnsembleParams {
  double decay = 0.1;     // weight exp(-decay * age)
  bool discrete = false;  // vote over integer action ids instead of averaging
  int max_chunks = 0;     // chunks kept (0: as many as can still cover a step, i.e. chunk_size)
  struct Snap {
    int column;
    float low, high;
  };
  std::vector<Snap> snap;  // two-state columns of continuous actions
};

// The spec's ensembling: discrete for navigation, its binary dimensions snapped.
EnsembleParams EnsembleParamsFor(const EmbodimentSpec& spec, double decay);

class ChunkEnsembler {
 public:
  explicit ChunkEnsembler(const EnsembleParams& params = {}) : params_(params) {}
  // Adds the chunk decoded from the observation of `step` (a chunk for a step already stored
  // replaces it). A malformed chunk, or one of another shape than the first one (kept across
  // Reset: a robot's action space does not change between episodes), throws core::ConfigError.
  void Add(uint32_t step, const ActionChunk& chunk);
  // The action for `step`, or nullopt when no stored chunk covers it. Drops chunks that end
  // before `step`.
  std::optional<std::vector<float>> ActionAt(uint32_t step);
  void Reset();  // a new episode
  size_t stored() const { return chunks_.size(); }

 private:
  struct Stored {
    uint32_t step;
    ActionChunk chunk;
  };
  EnsembleParams params_;
  std::deque<Stored> chunks_;  // oldest first, steps strictly increasing
  int chunk_size_ = 0;         // shape of the first chunk; 0 until one was added
  int action_dim_ = 0;
};

}  // namespace anyact::embodiments::sdk
