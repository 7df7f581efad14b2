#pragma once
// The phrasing of R2R-style instructions: slots of alternative wordings, parsed from one table,
// and the colour words for furniture. Kept apart from the code that decides what is true of a path.

#include <functional>
#include <map>
#include <string>

#include "sim_clients/planar_nav/geometry.h"

namespace anyact::sim::nav::instruction {

// Slot name -> its alternatives ("a|b|c"), parsed once from the table.
const std::map<std::string, std::string, std::less<>>& Slots();

// A colour word and its reference colour.
struct Named {
  const char* name;
  int r, g, b;
};
// The nearest named colour to c.
const Named& Nearest(Rgb c);

}  // namespace anyact::sim::nav::instruction
