// anyact serve --models DIR: the policy server, until Ctrl-C.

#include <atomic>
#include <memory>

#include "core/error.h"
#include "core/log.h"
#include "policy_server/server.h"
#include "tools/dds_options.h"
#include "tools/stop_signals.h"
#include "tools/verbs.h"

namespace anyact::tools {
namespace {

std::atomic<bool>& g_stop = StopFlag();

struct ServeOptions {
  DdsOptions dds;
  std::string models = "models/default";
  int max_batch = 8;
  int max_wait_us = 2000;
  int active_window_ms = 1000;
  double temperature = 0.75;
  double top_p = 0.9;
  uint64_t seed = 0;
  int threads = 1;
};

}  // namespace

void RegisterServe(CLI::App& app) {
  auto* sub = app.add_subcommand("serve", "Run the policy server: latent actions for every robot");
  auto o = std::make_shared<ServeOptions>();
  sub->add_option("--models", o->models, "models folder (manifest.yaml)")->capture_default_str();
  sub->add_option("--max-batch", o->max_batch, "requests served in one forward pass at most")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  sub->add_option("--max-wait-us", o->max_wait_us,
                  "how long the oldest request waits for others to join its batch")
      ->capture_default_str()
      ->check(CLI::Range(0, 10000000));
  sub->add_option("--active-window-ms", o->active_window_ms,
                  "a batch goes at once when every robot heard from within this window has a "
                  "request in it (0: always wait --max-wait-us)")
      ->capture_default_str()
      ->check(CLI::Range(0, 3600000));
  sub->add_option("--temperature", o->temperature, "token sampling temperature (0: greedy)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  sub->add_option("--top-p", o->top_p, "nucleus sampling mass")
      ->capture_default_str()
      ->check(CLI::Range(1e-6, 1.0));
  sub->add_option("--seed", o->seed, "with a request's ids, seeds its token draws")
      ->capture_default_str();
  sub->add_option("--threads", o->threads, "compute threads of the model host")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  AddDdsOptions(sub, &o->dds);
  SetAction(sub, [o] {
    StopOnSignals();
    if (o->max_wait_us < 0)
      throw core::ConfigError("command line", "--max-wait-us", std::to_string(o->max_wait_us),
                              "must not be negative");
    if (o->threads < 1)
      throw core::ConfigError("command line", "--threads", std::to_string(o->threads),
                              "must be at least 1");
    policy_server::ServerOptions so;
    so.models = o->models;
    so.batch = {.max_batch = o->max_batch,
                .max_wait_ns = int64_t(o->max_wait_us) * 1000,
                .active_window_ns = int64_t(o->active_window_ms) * 1'000'000};
    so.host = {
        .temperature = o->temperature, .top_p = o->top_p, .seed = o->seed, .threads = o->threads};
    auto participant = transport::Participant::Create(ToConfig(o->dds, "anyact-serve"));
    policy_server::PolicyServer server(participant.get(), so);
    server.Run(g_stop);
    return 0;
  });
}

}  // namespace anyact::tools
