#pragma once
// Output options checked before any work starts: the folder is made, as every verb does, and must
// be writable, and a file's ending must be one the verb can write. Each failure is a
// core::ConfigError naming the option and the path, never a library's message after the work.

#include <initializer_list>
#include <string>
#include <string_view>

namespace anyact::tools {

// A file to be written: its folder is made and must be writable; with `endings`, the file name
// must end in one of them (".png", ".mp4").
void CheckOutputFile(const std::string& verb, const std::string& option, const std::string& path,
                     std::initializer_list<std::string_view> endings = {});

// A folder to be written into: made if missing, and writable.
void CheckOutputFolder(const std::string& verb, const std::string& option, const std::string& path);

}  // namespace anyact::tools
