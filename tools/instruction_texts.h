#pragma once
// Every word the simulators' instructions use (the arm suites' and navigation's phrase table):
// the one vocabulary of a models folder, so a policy reads every embodiment's instructions.

#include <string>
#include <vector>

namespace anyact::tools {

std::vector<std::string> InstructionTexts();

}  // namespace anyact::tools
