// anyact eval offline --models DIR --embodiment E --suite S | --nav SPLIT: the episodes of
// `anyact client` in one process without DDS. The model host (a batch of one) and the robot's
// decoder are called directly, with the runner's episode ids, history tokens, fp16 embeddings
// and temporal ensembling, so the rows equal those `anyact eval live` collects from the wire.

#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "core/error.h"
#include "core/progress.h"
#include "embodiments/robots.h"
#include "embodiments/sdk/runner.h"
#include "embodiments/sdk/token_history.h"
#include "learning/decoders/torch_decoder.h"
#include "learning/policy/model_folder.h"
#include "policy_server/model_host.h"
#include "tools/episode_videos.h"
#include "tools/eval_episodes.h"
#include "tools/host_reply.h"
#include "tools/verbs.h"

namespace anyact::tools {
namespace {

namespace sdk = embodiments::sdk;

// One thread for the model host, the server's default (anyact serve --threads). The host pins
// torch's and OpenBLAS's pools process-wide, so the decoder runs on one thread too, as `eval
// live` runs every client: a BLAS at two threads changes the decoder's floats in the last bits.
constexpr int kThreads = 1;

struct EvalOfflineOptions {
  EvalSetOptions set;
  std::string embodiment;
  int workers = 1;     // threads, each with its own simulator, model host and decoder
  std::string render;  // a video per episode into this folder
  bool per_task = false;
  double ensemble_decay = sdk::RunnerOptions{}.ensemble_decay;
};

class OfflineEpisodes {
 public:
  OfflineEpisodes(const EvalOfflineOptions& o, sdk::EmbodimentSpec spec, std::string suite)
      : spec_(std::move(spec)), suite_(std::move(suite)), decay_(o.ensemble_decay) {
    env_ = embodiments::MakeEnvironment(spec_, {.suite = suite_,
                                                .nav_episodes = o.set.episodes,
                                                .nav_scale = o.set.nav_scale,
                                                .max_steps = o.set.max_steps,
                                                .oracle_stop = o.set.oracle_stop});
    decoder_ =
        embodiments::BindDecoder(spec_, learning::decoders::LoadTorchDecoder(o.set.models, spec_));
    history_k_ = spec_.FrameInterval(learning::policy::ReadManifest(o.set.models).history_window_s);
    host_ = policy_server::ModelHost::Load(o.set.models, {.temperature = o.set.temperature,
                                                          .top_p = o.set.top_p,
                                                          .seed = o.set.seed,
                                                          .threads = kThreads});
  }
  const sim::Environment& env() const { return *env_; }

  // One episode as the runner plays it in lock-step (--clock sim): observe, request, decode,
  // ensemble, apply; a request carries the tokens of k steps earlier as history.
  EpisodeRow Run(const sim::EpisodeSpec& episode, const std::string& render) {
    EpisodeVideos video(render, spec_.name + "_" + suite_, spec_.control_rate_hz);
    const uint64_t id = sdk::EpisodeId(suite_, 0, episode);
    env_->Reset(episode);
    decoder_->Reset();
    sdk::ChunkEnsembler ensembler(sdk::EnsembleParamsFor(spec_, decay_));
    sdk::TokenHistory past(history_k_);
    sim::EnvObservation obs;
    for (uint32_t step = 0; !env_->Done(); ++step) {
      env_->Observe(&obs);
      const std::optional<msg::Tokens> history = past.For(step);
      video.Frame(id, episode.task, episode.trial, obs);
      const msg::Observation request = sdk::MakeRequest(spec_.id, id, step, obs, history);
      WireReply reply;
      RunThroughHost(*host_, request, obs.proprio, &reply);
      ensembler.Add(step, decoder_->Decode(reply.latent));
      past.Add(step, reply.host.tokens);
      const std::optional<std::vector<float>> action = ensembler.ActionAt(step);
      if (action)
        env_->Apply(*action);
      else
        env_->Hold();
    }
    return Row(episode, id);
  }

 private:
  // The row of the finished episode, with names and values as its EpisodeEvent carries them.
  EpisodeRow Row(const sim::EpisodeSpec& episode, uint64_t id) const {
    const sim::EpisodeOutcome out = env_->Outcome();
    EpisodeRow row{.embodiment = spec_.name,
                   .suite = suite_.substr(0, msg::kMaxNameLength),
                   .episode_id = id,
                   .task = out.task.substr(0, msg::kMaxNameLength),
                   .trial = episode.trial,
                   .success = out.success,
                   .steps = out.steps,
                   .state_hash = static_cast<uint32_t>(sdk::StateHashMetric(env_->StateHash()))};
    for (const auto& [name, value] : out.metrics)
      row.metrics.emplace_back(name.substr(0, msg::kMaxNameLength), static_cast<float>(value));
    return row;
  }

  sdk::EmbodimentSpec spec_;
  std::string suite_;
  double decay_;
  std::unique_ptr<sim::Environment> env_;
  std::unique_ptr<sdk::Decoder> decoder_;
  std::unique_ptr<policy_server::ModelHost> host_;
  int history_k_ = 1;
};

int RunOffline(const EvalOfflineOptions& o) {
  if (o.embodiment.empty())
    throw core::ConfigError("command line", "--embodiment", "", "names the robot to evaluate");
  sdk::EmbodimentSpec spec = sdk::LoadEmbodimentSpec(o.embodiment);
  CheckSuitesUsed({spec}, o.set);
  const std::string suite = SuiteFor(spec, o.set);
  if (o.workers < 1)
    throw core::ConfigError("command line", "--workers", std::to_string(o.workers), ">= 1");
  // Runners are built here, one at a time (model loading and MuJoCo's parser are not meant to
  // run concurrently); each episode depends only on its own ids, so the split changes no row.
  std::vector<std::unique_ptr<OfflineEpisodes>> runners;
  for (int w = 0; w < o.workers; ++w)
    runners.push_back(std::make_unique<OfflineEpisodes>(o, spec, suite));
  const std::vector<sim::EpisodeSpec> episodes =
      embodiments::EpisodeList(spec, runners.front()->env(), o.set.tasks, o.set.trials);
  std::vector<EpisodeRow> rows(episodes.size());
  {
    core::Progress progress(spec.name + " " + suite + " offline", int64_t(episodes.size()));
    std::atomic<size_t> next{0}, done{0};
    std::atomic<bool> failed{false};
    std::mutex error_mutex;
    std::exception_ptr error;
    auto work = [&](OfflineEpisodes* runner) {
      for (size_t i; (i = next++) < episodes.size();) {
        try {
          rows[i] = runner->Run(episodes[i], o.render);
        } catch (...) {
          const std::lock_guard<std::mutex> lock(error_mutex);
          if (!error) error = std::current_exception();
          failed = true;
          next = episodes.size();
        }
        ++done;
      }
    };
    std::vector<std::thread> threads;
    for (int w = 1; w < o.workers; ++w) threads.emplace_back(work, runners[size_t(w)].get());
    std::thread main_worker(work, runners.front().get());
    while (done < episodes.size() && !failed) {
      progress.Update(int64_t(done.load()));
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    main_worker.join();
    for (std::thread& t : threads) t.join();
    if (error) std::rethrow_exception(error);
    progress.Update(int64_t(done.load()));
  }
  PrintEpisodeTable(rows);
  PrintEvalSummary(rows);
  if (o.per_task) PrintTaskSummary(rows);
  return 0;
}

}  // namespace

void RegisterEvalOffline(CLI::App* eval) {
  auto* sub = eval->add_subcommand(
      "offline",
      "A robot's episodes in one process without DDS: the policy and decoder called directly");
  auto o = std::make_shared<EvalOfflineOptions>();
  sub->add_option("--embodiment", o->embodiment, "robot (a folder of embodiments/)");
  AddEvalSetOptions(sub, &o->set);
  sub->add_option("--workers", o->workers, "episodes run at once, one thread each")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  sub->add_flag("--per-task", o->per_task, "also print the success rate of each task");
  sub->add_option("--render", o->render, "write every episode's camera view as an mp4 into DIR");
  AddEnsembleDecayOption(sub, &o->ensemble_decay);
  SetAction(sub, [o] { return RunOffline(*o); });
}

}  // namespace anyact::tools
