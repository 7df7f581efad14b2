// anyact new robot NAME [--dir EMBODIMENTS]: copies embodiments/template into embodiments/NAME
// with the template's names replaced (spec name, namespace, library, binding), and adds the
// registration line anyact_robot(NAME) to embodiments/CMakeLists.txt. Nothing is written when a
// check fails: the name must be a new lower-case identifier that is not a C++ keyword.

#include "tools/new_robot.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "core/error.h"
#include "embodiments/sdk/embodiment_spec.h"
#include "tools/verbs.h"

namespace anyact::tools {
namespace {

namespace fs = std::filesystem;

struct NewRobotOptions {
  std::string name;
  std::string dir;  // the embodiments folder ("" the one anyact reads)
};

std::string Slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

void Write(const fs::path& p, const std::string& text) {
  std::ofstream f(p);
  f << text;
  if (!f) throw core::RuntimeError("new robot: cannot write " + p.string());
}

std::string ReplaceAll(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

void CheckName(const std::string& name, const fs::path& dir) {
  // Also a namespace and part of a C++ function name, so an identifier that is not a keyword.
  static const std::set<std::string> kKeywords = {
      "alignas",  "alignof", "and",     "asm",     "auto",     "bool",     "break",   "case",
      "catch",    "char",    "class",   "const",   "continue", "default",  "delete",  "do",
      "double",   "else",    "enum",    "export",  "extern",   "false",    "float",   "for",
      "friend",   "goto",    "if",      "inline",  "int",      "long",     "module",  "mutable",
      "new",      "not",     "or",      "private", "public",   "register", "return",  "short",
      "signed",   "sizeof",  "static",  "struct",  "switch",   "template", "this",    "throw",
      "true",     "try",     "typedef", "union",   "unsigned", "using",    "virtual", "void",
      "volatile", "while",   "sdk"};
  if (!std::regex_match(name, std::regex("[a-z][a-z0-9_]{0,30}")) || kKeywords.contains(name))
    throw core::ConfigError("command line", "NAME", name,
                            "must be a lower-case identifier (a-z, 0-9, _; at most 31) and not a "
                            "C++ keyword: it names the folder, the spec and a namespace");
  if (fs::exists(dir / name))
    throw core::ConfigError("command line", "NAME", name,
                            "already exists: " + (dir / name).string());
  if (!fs::is_directory(dir / "template"))
    throw core::ConfigError("command line", "--dir", dir.string(), "has no template folder");
  if (!fs::is_regular_file(dir / "CMakeLists.txt"))
    throw core::ConfigError("command line", "--dir", dir.string(), "has no CMakeLists.txt");
}

int Run(const NewRobotOptions& o) {
  const fs::path dir =
      o.dir.empty() ? fs::path(embodiments::sdk::EmbodimentsDir()) : fs::path(o.dir);
  CheckName(o.name, dir);
  const std::string cmake = Slurp(dir / "CMakeLists.txt");
  const std::string line = "anyact_robot(" + o.name + ")";
  const size_t last = cmake.rfind("\nanyact_robot(");
  if (last == std::string::npos)
    throw core::ConfigError(dir.string() + "/CMakeLists.txt", "anyact_robot", "",
                            "no registration line to add the new one after");
  // The texts first, then the files: a failure before writing leaves the tree as it was.
  std::vector<std::pair<fs::path, std::string>> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir / "template")) {
    if (!e.is_regular_file()) continue;
    std::string text = Slurp(e.path());
    text = ReplaceAll(text, "template_robot", o.name);
    text =
        ReplaceAll(text, "ANYACT_ROBOT_BINDING(template)", "ANYACT_ROBOT_BINDING(" + o.name + ")");
    text = ReplaceAll(text, "anyact_robot_template", "anyact_robot_" + o.name);
    text = ReplaceAll(text, "anyact_robot(template)", line);
    text = ReplaceAll(text, "name: template", "name: " + o.name);
    files.emplace_back(dir / o.name / e.path().filename(), std::move(text));
  }
  const size_t end = cmake.find('\n', last + 1);
  std::string registered = cmake;
  registered.insert(end == std::string::npos ? registered.size() : end, "\n" + line);
  fs::create_directories(dir / o.name);
  for (const auto& [path, text] : files) Write(path, text);
  Write(dir / "CMakeLists.txt", registered);
  std::printf(
      "made %s/ (%zu files) and registered it with %s in %s/CMakeLists.txt\n"
      "next: describe the robot in %s/spec.yaml, bind its simulator or driver in %s/binding.cc,\n"
      "then build (scripts/build.sh) and run the conformance test:\n"
      "  ctest --test-dir build -R 'RobotConformanceTest.*%s'\n"
      "docs/adding-a-robot.md has the rest: demos, decoder, launch file.\n",
      (dir / o.name).c_str(), files.size(), line.c_str(), dir.c_str(), (dir / o.name).c_str(),
      (dir / o.name).c_str(), o.name.c_str());
  return 0;
}

}  // namespace

void RegisterNew(CLI::App& app) {
  auto* created = app.add_subcommand("new", "Start something new from its template");
  created->require_subcommand(1);
  auto o = std::make_shared<NewRobotOptions>();
  auto* sub = created->add_subcommand(
      "robot",
      "A robot folder from embodiments/template, registered in embodiments/CMakeLists.txt");
  sub->add_option("NAME", o->name, "the robot's name: folder, spec name and namespace")->required();
  sub->add_option("--dir", o->dir, "the embodiments folder (default: the one anyact reads)");
  SetAction(sub, [o] { return Run(*o); });
}

}  // namespace anyact::tools
