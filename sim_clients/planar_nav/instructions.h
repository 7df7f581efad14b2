#pragma once
// R2R-style navigation instructions written from a shortest path in a floor plan: the rooms it
// leaves and enters, its turns, the furniture it passes and where it ends. R2R has three
// annotators per path, so a path gets three phrasings at different levels of detail; that spread
// of detail, not padding, is what gives R2R's length statistics. Same seed, same text.

#include <cstdint>
#include <string>
#include <vector>

#include "sim_clients/planar_nav/floor_plan.h"
#include "sim_clients/planar_nav/geometry.h"

namespace anyact::sim::nav {

struct InstructionParams {
  int count = 3;  // instructions per path, each phrased differently
};

// `count` different instructions for one path (start first, corners, goal last, as
// GeodesicField::PathFrom gives it) walked from a start facing start_yaw: imperative, second
// person, 1-4 sentences, capitalised and ending in a period.
std::vector<std::string> GenerateInstructions(const FloorPlan& plan, const std::vector<Vec2>& path,
                                              double start_yaw, uint64_t seed,
                                              const InstructionParams& params = {});

// Lower-case word tokens as R2R's tokenizer splits them: runs of letters and apostrophes, with
// punctuation dropped. For vocabulary statistics and the word-level tokenizer.
std::vector<std::string> Words(const std::string& instruction);

// The nearest colour word of a small named palette ("red", "blue", "beige", ...) to c.
const char* ColourName(Rgb c);

}  // namespace anyact::sim::nav
