#pragma once
// Exceptions for bad user input found at start-up (config files, command lines). They name the
// source, the key and the value; main() catches them once and exits with the message.

#include <stdexcept>
#include <string>

namespace anyact::core {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& source, const std::string& key, const std::string& value,
              const std::string& why)
      : std::runtime_error(source + ": " + key + "=" + (value.empty() ? "''" : value) + ": " +
                           why) {}
};

// A failure of the environment (a DDS participant that cannot be created, a missing file).
class RuntimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace anyact::core
