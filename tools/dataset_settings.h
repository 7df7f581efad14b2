#pragma once
// The settings a dataset was generated with, kept as its file-level attributes, so a resumed or
// extended run can never mix demos made with other settings into one file.

#include <map>
#include <string>

namespace anyact::tools {

using Settings = std::map<std::string, std::string>;  // option name (without --) -> value

// Throws core::ConfigError naming the first setting whose value differs from (or is missing in)
// the existing HDF5 file at `path`, with both values. Does nothing when there is no such file.
void CheckSettings(const std::string& verb, const std::string& path, const Settings& settings);

}  // namespace anyact::tools
