#include "embodiments/sdk/episode_recorder.h"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fmt/format.h>

#include "core/check.h"
#include "core/error.h"
#include "core/log.h"
#include "learning/datasets/hdf5_dataset.h"
#include "transport/messages.h"

namespace anyact::embodiments::sdk {
namespace {

constexpr int32_t kNoHistory = -1;  // the layout's history value for "none"
constexpr float kNoAction = -1;     // a navigation hold: no id was executed

// Claims `path` for this recorder: created here, or replaced with `force`. O_EXCL makes the
// refusal atomic, so two clients given the same file cannot both write it.
void Claim(const std::string& path, bool force, const std::string& key) {
  if (force && std::filesystem::is_directory(path))
    throw core::ConfigError("command line", key, path, "is a folder, not a file");
  const int fd = ::open(path.c_str(), O_CREAT | O_WRONLY | (force ? O_TRUNC : O_EXCL), 0644);
  if (fd < 0 && errno == EEXIST)
    throw core::ConfigError("command line", key, path, "exists; give --force to replace it");
  if (fd < 0) throw core::RuntimeError(path + ": cannot create: " + std::strerror(errno));
  ::close(fd);
}

}  // namespace

std::string StepRanges(const std::vector<int>& steps) {
  std::string out;
  for (size_t i = 0; i < steps.size();) {
    size_t j = i;
    while (j + 1 < steps.size() && steps[j + 1] == steps[j] + 1) ++j;
    if (!out.empty()) out += ',';
    out += j == i ? std::to_string(steps[i]) : fmt::format("{}-{}", steps[i], steps[j]);
    i = j + 1;
  }
  return out;
}

struct EpisodeRecorder::State {
  std::string path;
  EmbodimentSpec spec;
  RecorderOptions options;
  learning::DatasetWriter writer;
  // The episode being recorded.
  bool open = false;
  uint64_t episode_id = 0;
  learning::Demo demo;
  std::array<int32_t, kNumLatentTokens> tokens{}, history{};  // in effect now
  std::vector<int> held, replies;

  State(std::string p, const EmbodimentSpec& s, const RecorderOptions& o, learning::DatasetWriter w)
      : path(std::move(p)), spec(s), options(o), writer(std::move(w)) {}

  void Begin(const EpisodeReport& r, const sim::EnvObservation& obs) {
    open = true;
    episode_id = r.episode_id;
    demo = learning::Demo{};
    demo.instruction = obs.instruction;
    demo.embodiment = spec.name;
    // The embodiment's id, also for a second instance of it (its wire id is an attribute).
    demo.embodiment_id = msg::EmbodimentIdFromName(spec.name);
    demo.control_rate_hz = static_cast<float>(spec.control_rate_hz);
    demo.camera = spec.camera.name;
    demo.height = spec.camera.height;
    demo.width = spec.camera.width;
    demo.proprio_dim = spec.proprio_dim;
    demo.action_dim = spec.action_dim();
    demo.latent.num_tokens = options.latent ? kNumLatentTokens : 0;
    demo.latent.num_codes = msg::kNumCodes;
    demo.latent.k = spec.FrameInterval();
    demo.latent.model = "policy " + options.model;
    tokens.fill(0);
    history.fill(kNoHistory);
    held.clear();
    replies.clear();
  }

  [[noreturn]] void Bad(const EpisodeReport& r, const std::string& what) const {
    throw core::RuntimeError(fmt::format("{}: {} task {} trial {} step {}: {}", path, spec.name,
                                         r.spec.task, r.spec.trial, demo.num_steps, what));
  }
};

EpisodeRecorder::EpisodeRecorder(std::unique_ptr<State> state) : state_(std::move(state)) {}
EpisodeRecorder::EpisodeRecorder(EpisodeRecorder&& other) noexcept = default;
EpisodeRecorder& EpisodeRecorder::operator=(EpisodeRecorder&& other) noexcept = default;
EpisodeRecorder::~EpisodeRecorder() {
  try {
    Close();
  } catch (const std::exception& e) {
    core::LogError("{}", e.what());
  }
}

EpisodeRecorder EpisodeRecorder::Create(const std::string& path, const EmbodimentSpec& spec,
                                        const RecorderOptions& options) {
  if (path.empty()) throw core::ConfigError("command line", options.key, path, "names a file");
  if (spec.kind == EmbodimentKind::kVideoOnly)
    throw core::ConfigError("command line", "--embodiment", spec.name,
                            "is video only: it runs no episodes to record");
  Claim(path, options.force, options.key);
  std::map<std::string, std::string> file = options.file_attributes;
  file["embodiment"] = spec.name;  // one robot per file, by construction
  file["suite"] = options.suite;
  file.try_emplace("generator", "anyact client --record");
  auto writer = learning::DatasetWriter::Create(path, file);
  return EpisodeRecorder(std::make_unique<State>(path, spec, options, std::move(writer)));
}

void EpisodeRecorder::Step(const EpisodeReport& r, const StepRecord& step) {
  ANYACT_CHECK(state_ != nullptr);  // not after Close()
  State& s = *state_;
  const sim::EnvObservation& obs = *step.observation;
  if (!s.open) s.Begin(r, obs);
  if (r.episode_id != s.episode_id) s.Bad(r, "a step of another episode before End()");
  learning::Demo& d = s.demo;
  // The observation the action was chosen from.
  if (obs.width != d.width || obs.height != d.height ||
      obs.rgb.size() != size_t(d.width) * size_t(d.height) * 3)
    s.Bad(r, fmt::format("a {}x{} frame of {} bytes, the spec's camera is {}x{}", obs.width,
                         obs.height, obs.rgb.size(), d.width, d.height));
  if (obs.proprio.size() != size_t(d.proprio_dim))
    s.Bad(r, fmt::format("{} proprio values, the spec has {}", obs.proprio.size(), d.proprio_dim));
  // What was applied; navigation's hold applies nothing.
  const bool no_action = step.applied.empty() && step.held && s.spec.discrete();
  if (step.applied.size() != size_t(d.action_dim) && !no_action)
    s.Bad(r, fmt::format("{} applied values{}, the spec has {}", step.applied.size(),
                         step.held ? " (a hold)" : "", d.action_dim));
  d.frames.insert(d.frames.end(), obs.rgb.begin(), obs.rgb.end());
  d.proprio.insert(d.proprio.end(), obs.proprio.begin(), obs.proprio.end());
  for (const auto& [key, values] : obs.low_dim) {
    learning::LowDimSeries& series = d.low_dim[key];
    if (d.num_steps == 0) series.dim = static_cast<int>(values.size());
    if (series.dim != static_cast<int>(values.size()) ||
        series.values.size() != size_t(series.dim) * d.num_steps)
      s.Bad(r, fmt::format("state '{}' of {} values at step {}, {} before", key, values.size(),
                           d.num_steps, series.dim));
    series.values.insert(series.values.end(), values.begin(), values.end());
  }
  if (no_action) {
    d.actions.insert(d.actions.end(), size_t(d.action_dim), kNoAction);
  } else {
    d.actions.insert(d.actions.end(), step.applied.begin(), step.applied.end());
  }
  // The tokens in effect: a new reply's, whose request carried the previous ones as history.
  if (step.tokens) {
    if (s.replies.empty()) {
      s.history.fill(kNoHistory);
    } else {
      s.history = s.tokens;
    }
    for (int i = 0; i < kNumLatentTokens; ++i) s.tokens[i] = (*step.tokens)[i];
    s.replies.push_back(d.num_steps);
  }
  if (s.options.latent) {
    d.latent.tokens.insert(d.latent.tokens.end(), s.tokens.begin(), s.tokens.end());
    d.latent.history.insert(d.latent.history.end(), s.history.begin(), s.history.end());
  }
  if (step.held) s.held.push_back(d.num_steps);
  ++d.num_steps;
}

bool EpisodeRecorder::End(const EpisodeReport& r) {
  ANYACT_CHECK(state_ != nullptr);  // not after Close()
  State& s = *state_;
  if (!s.open) return false;  // no step ran
  if (r.episode_id != s.episode_id) s.Bad(r, "End() of an episode that is not being recorded");
  s.open = false;
  learning::Demo& d = s.demo;
  if (d.num_steps == 0) return false;  // its first step was rejected
  d.success = r.outcome.success;
  d.attributes = s.options.attributes;
  d.attributes["suite"] = s.options.suite;
  d.attributes["task_id"] = std::to_string(r.spec.task);
  d.attributes["task"] = r.outcome.task;
  d.attributes["init_index"] = std::to_string(r.spec.trial);
  d.attributes["wire_episode_id"] = std::to_string(r.episode_id);
  if (s.spec.id != d.embodiment_id) d.attributes["wire_embodiment_id"] = std::to_string(s.spec.id);
  d.attributes["held_steps"] = StepRanges(s.held);
  d.attributes["held_count"] = std::to_string(s.held.size());
  d.attributes["reply_steps"] = StepRanges(s.replies);
  d.attributes["stale_replies"] = std::to_string(r.stale_replies);
  d.attributes["complete"] = r.complete ? "true" : "false";
  d.attributes["final_state_hash"] = fmt::format("{:016x}", r.final_state_hash);
  for (const auto& [name, value] : r.outcome.metrics)
    d.attributes["metric_" + name] = fmt::format("{}", value);
  s.writer.Write(d);
  d = learning::Demo{};  // frames can be large: free them before the next episode
  return true;
}

void EpisodeRecorder::Discard() {
  ANYACT_CHECK(state_ != nullptr);  // not after Close()
  state_->open = false;
  state_->demo = learning::Demo{};
}

int EpisodeRecorder::demos() const { return state_ ? state_->writer.size() : 0; }

void EpisodeRecorder::Close() {
  if (!state_) return;
  const std::unique_ptr<State> s = std::move(state_);
  if (s->open) core::LogWarn("{}: the last episode never ended; it is not recorded", s->path);
  s->writer.Close();
}

}  // namespace anyact::embodiments::sdk
