#pragma once
// `anyact client --record FILE.h5`: every episode the runner drives, written as one demo of the
// project's dataset layout (learning/datasets/hdf5_dataset.h) as soon as it ends, with the latent
// tokens the policy server sent for it. One file holds one robot: the recorder is made for one
// spec, never appends, and refuses an existing file unless told to replace it.
//
//   EpisodeRecorder rec = EpisodeRecorder::Create("run.h5", spec, {.suite = "spatial"});
//   runner.Run(episodes, stop, [&](const auto& r, const auto& s) { rec.Step(r, s); },
//              [&](const auto& r) { rec.End(r); });
//   rec.Close();
//
// What a demo holds, beyond the layout's own fields (embodiment, id, rate, camera, success):
//   obs/<camera>_rgb, obs/proprio   the observation each step's action was chosen from
//   actions                         what the environment reports as applied (after clipping);
//                                   a navigation hold applies nothing and is stored as -1, which
//                                   Apply also holds on, so replaying `actions` replays the run
//   latent/tokens                   the server's tokens in effect at the step (its latest accepted
//                                   reply); 0 before the first reply
//   latent/history                  the tokens sent as history with that reply's request; -1
//                                   for the episode's first reply
//   latent attrs                    num_codes: the wire's codebook; k: the spec's frame interval;
//                                   model: "policy " + the options' model
//   embodiment_id                   the embodiment's (a second --instance's wire id goes in the
//                                   attribute wire_embodiment_id)
//   attributes                      suite, task_id, task, init_index (the trial), wire_episode_id,
//                                   held_steps and reply_steps (step ranges, "0-2,7"; "" none),
//                                   held_count, stale_replies, complete ("false": stopped early),
//                                   final_state_hash (16 hex digits, Environment::StateHash()
//                                   after the last step), metric_<name> of the outcome, and the
//                                   options' attributes
// A held step (the safe hold: no reply in time) executed no token: it is listed in held_steps,
// and its tokens row repeats the tokens in effect so the array stays dense.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "embodiments/sdk/embodiment_spec.h"
#include "embodiments/sdk/runner.h"

namespace anyact::embodiments::sdk {

struct RecorderOptions {
  std::string suite;   // attribute "suite": the arm suite or navigation split
  std::string model;   // the policy that produced the tokens (latent/model is "policy " + model)
  bool force = false;  // replace an existing file; without it an existing file is refused
  bool latent = true;  // false: no latent group (an expert's demos, to be labelled by `label`)
  std::string key = "--record";  // the option that named the file, for errors
  std::map<std::string, std::string> attributes;       // added to every demo (clock, max_steps)
  std::map<std::string, std::string> file_attributes;  // on data (generator, command)
};

class EpisodeRecorder {
 public:
  // Creates `path`. Throws core::ConfigError naming "--record" when it exists and !force (checked
  // atomically: two clients never share a file), core::RuntimeError when it cannot be written.
  static EpisodeRecorder Create(const std::string& path, const EmbodimentSpec& spec,
                                const RecorderOptions& options);

  EpisodeRecorder(EpisodeRecorder&& other) noexcept;
  EpisodeRecorder& operator=(EpisodeRecorder&& other) noexcept;
  ~EpisodeRecorder();  // closes; a failure there is logged

  // One executed step of `episode` (a StepSink). Throws core::RuntimeError for an observation
  // or applied action that does not fit the spec, or steps of two episodes interleaved.
  void Step(const EpisodeReport& episode, const StepRecord& step);
  // The episode ended (its report has the outcome and final hash): writes its demo and flushes.
  // An episode without steps writes nothing. Returns whether a demo was written.
  bool End(const EpisodeReport& episode);
  // Drops the episode being recorded without writing it (an expert's failed episode).
  void Discard();
  int demos() const;  // written so far
  void Close();

 private:
  struct State;
  explicit EpisodeRecorder(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

// "0-2,7,9-10" for sorted step indices; "" for none.
std::string StepRanges(const std::vector<int>& steps);

}  // namespace anyact::embodiments::sdk
