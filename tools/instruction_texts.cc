#include "tools/instruction_texts.h"

#include "sim_clients/mujoco_arm/suites.h"
#include "sim_clients/planar_nav/instruction_grammar.h"

namespace anyact::tools {

std::vector<std::string> InstructionTexts() {
  std::vector<std::string> texts;
  for (const std::string& suite : sim::arm::SuiteNames())
    for (const auto& task : sim::arm::Suite(suite)) texts.push_back(task.instruction);
  for (const auto& [slot, alternatives] : sim::nav::instruction::Slots()) {
    std::string t = alternatives;
    for (char& c : t) c = c == '|' ? ' ' : c;
    texts.push_back(t);
  }
  return texts;
}

}  // namespace anyact::tools
