#include "tools/training_run.h"

#include <cstdio>
#include <fstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "core/error.h"
#include "tools/verbs.h"

namespace anyact::tools {

namespace fs = std::filesystem;

bool PrepareOut(const std::string& verb, const fs::path& out, bool resume, bool force) {
  if (resume && force)
    throw core::ConfigError(verb, "--force", "true", "contradicts --resume; give one");
  if (!resume && !force && fs::exists(out) && !fs::is_empty(out)) {
    throw core::ConfigError(verb, "--out", out.string(),
                            "holds an earlier run; give --resume to continue it or --force to "
                            "start over");
  }
  fs::create_directories(out);
  return resume && fs::exists(out / "checkpoint.pt");
}

int64_t ReadStep(const fs::path& path) {
  std::ifstream in(path);
  int64_t step = 0;
  if (!(in >> step)) throw core::RuntimeError(path.string() + ": cannot read the step");
  return step;
}

void WriteStep(const fs::path& path, int64_t step) { std::ofstream(path) << step << "\n"; }

void KeepCsvRowsUpTo(const fs::path& path, int64_t step) {
  std::ifstream in(path);
  std::string line, kept;
  for (bool header = true; std::getline(in, line); header = false)
    if (header || std::stoll(line.substr(0, line.find(','))) <= step) kept += line + "\n";
  in.close();
  std::ofstream(path, std::ios::trunc) << kept;
}

std::string CommandText() {
  std::string text;
  for (const std::string& arg : CommandLine()) {
    if (!text.empty()) text += ' ';
    const bool quote = arg.find_first_of(" \t\"'") != std::string::npos || arg.empty();
    text += quote ? "'" + arg + "'" : arg;
  }
  return text;
}

}  // namespace anyact::tools

namespace anyact::tools {

std::string GitRevision() {
  const std::string dir = ANYACT_SOURCE_DIR;
  auto run = [](const std::string& cmd) {
    std::string out;
    if (FILE* p = popen(cmd.c_str(), "r")) {
      char buf[256];
      while (fgets(buf, sizeof buf, p)) out += buf;
      if (pclose(p) != 0) return std::string();
    }
    while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
    return out;
  };
  const std::string rev = run("git -C '" + dir + "' rev-parse --short=12 HEAD 2>/dev/null");
  if (rev.empty()) return "unknown";
  const std::string dirty =
      run("git -C '" + dir + "' status --porcelain --untracked-files=no 2>/dev/null");
  return dirty.empty() ? rev : rev + "-dirty";
}

void WriteModelRecord(const std::filesystem::path& path, const ModelRecord& r) {
  YAML::Emitter y;
  y << YAML::BeginMap << YAML::Key << "kind" << YAML::Value << r.kind;
  y << YAML::Key << "command" << YAML::Value << r.command;
  y << YAML::Key << "git_revision" << YAML::Value << GitRevision();
  y << YAML::Key << "seed" << YAML::Value << r.seed;
  y << YAML::Key << "steps" << YAML::Value << r.steps;
  y << YAML::Key << "wall_s" << YAML::Value << r.wall_s;
  y << YAML::Key << "data" << YAML::Value << r.data;
  y << YAML::Key << "settings" << YAML::Value << YAML::BeginMap;
  for (const auto& [k, v] : r.settings) y << YAML::Key << k << YAML::Value << v;
  y << YAML::EndMap << YAML::Key << "metrics" << YAML::Value << YAML::BeginMap;
  for (const auto& [k, v] : r.metrics) y << YAML::Key << k << YAML::Value << v;
  y << YAML::EndMap << YAML::EndMap;
  std::ofstream out(path);
  out << "# written by anyact; how this model was made and what it measured\n" << y.c_str() << "\n";
  if (!out) throw core::RuntimeError(path.string() + ": cannot write");
}

}  // namespace anyact::tools

namespace anyact::tools {

void AddLoopOptions(CLI::App* sub, LoopOptions* o) {
  sub->add_option("--data", o->data, "HDF5 datasets with features (and labels where needed)")
      ->required();
  sub->add_option("--steps", o->steps, "training steps")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000000));
  sub->add_option("--batch", o->batch, "steps of demos per batch")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  sub->add_option("--lr", o->lr, "AdamW peak learning rate (cosine to a tenth)")
      ->capture_default_str()
      ->check(CLI::Range(1e-12, 10.0));
  sub->add_option("--warmup", o->warmup, "linear warm-up steps")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000000));
  sub->add_option("--weight-decay", o->weight_decay, "AdamW weight decay")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  sub->add_option("--seed", o->seed, "seed of the weights, the batches and the validation pick")
      ->capture_default_str();
  sub->add_option("--log-every", o->log_every, "steps per losses.csv row")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000000));
  sub->add_option("--checkpoint-every", o->checkpoint_every, "steps per checkpoint")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000000));
  sub->add_flag("--resume", o->resume, "continue from the last checkpoint");
  sub->add_flag("--force", o->force, "start over where an earlier run is");
  sub->add_option("--threads", o->threads, "compute threads")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
}

void Validate(const std::string& verb, const LoopOptions& o) {
  for (const auto& [key, v] : {std::pair{"--steps", o.steps},
                               {"--batch", o.batch},
                               {"--log-every", o.log_every},
                               {"--checkpoint-every", o.checkpoint_every}}) {
    if (v < 1) throw core::ConfigError(verb, key, std::to_string(v), "must be >= 1");
  }
  if (o.warmup < 0) throw core::ConfigError(verb, "--warmup", std::to_string(o.warmup), ">= 0");
  if (!(o.lr > 0)) throw core::ConfigError(verb, "--lr", std::to_string(o.lr), "must be > 0");
  if (o.threads < 1)
    throw core::ConfigError(verb, "--threads", std::to_string(o.threads), "must be >= 1");
  for (const std::string& f : o.data)
    if (!fs::exists(f)) throw core::ConfigError(verb, "--data", f, "no such file");
}

ModelRecord MakeRecord(const std::string& kind, const LoopOptions& o, int64_t steps,
                       double wall_s) {
  ModelRecord r{
      .kind = kind, .command = CommandText(), .seed = o.seed, .steps = steps, .wall_s = wall_s};
  for (const std::string& f : o.data) r.data.push_back(fs::absolute(f).lexically_normal());
  auto s = [](auto v) { return fmt::format("{}", v); };
  r.settings = {{"steps", s(o.steps)},
                {"batch", s(o.batch)},
                {"lr", s(o.lr)},
                {"warmup", s(o.warmup)},
                {"weight_decay", s(o.weight_decay)},
                {"lr_schedule", "cosine to lr/10"}};
  return r;
}

}  // namespace anyact::tools
