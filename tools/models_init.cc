// anyact models init --out DIR --seed S: a models folder of seeded, untrained weights (backbone,
// policy, vocabulary, one decoder per robot), so the server and the clients run before any
// training. Its manifest says `trained: false`.

#include <filesystem>
#include <memory>
#include <sstream>

#include "core/error.h"
#include "core/log.h"
#include "embodiments/sdk/embodiment_spec.h"
#include "learning/decoders/latent_decoder.h"
#include "learning/lam/patch_backbone.h"
#include "learning/lam/word_tokenizer.h"
#include "learning/policy/latent_policy.h"
#include "learning/policy/model_folder.h"
#include "tools/instruction_texts.h"
#include "tools/verbs.h"

namespace anyact::tools {
namespace {

namespace fs = std::filesystem;
namespace sdk = embodiments::sdk;

struct InitOptions {
  std::string out;
  uint64_t seed = 1;
  bool force = false;
};

int Init(const InitOptions& o) {
  if (o.out.empty()) throw core::ConfigError("command line", "--out", "", "names the folder");
  if (fs::exists(o.out) && !o.force)
    throw core::ConfigError("command line", "--out", o.out, "exists; give --force to overwrite it");
  fs::create_directories(o.out + "/decoders");
  torch::manual_seed(o.seed);
  learning::policy::ModelManifest m;
  m.dir = o.out;
  m.version = "seeded-" + std::to_string(o.seed);
  m.trained = false;
  m.seed = o.seed;
  m.note = "seeded initial weights from `anyact models init --seed " + std::to_string(o.seed) +
           "`: for running the system, not for success";
  learning::lam::PatchEncoder backbone(learning::lam::PatchBackboneOptions{});
  backbone->Freeze();
  learning::lam::SavePatchEncoder(backbone, m.Path(m.backbone));
  const auto words = learning::lam::WordTokenizer::Build(InstructionTexts());
  words.Save(m.Path(m.words));
  learning::policy::PolicyOptions po;
  po.feature_dim = backbone->options().feature_dim;
  po.num_patches = backbone->options().num_patches();
  po.vocab_size = words.size();
  learning::policy::LatentPolicy policy(po);
  learning::policy::SavePolicy(policy, m.Path(m.policy));
  for (const std::string& name : sdk::EmbodimentNames()) {
    const sdk::EmbodimentSpec spec = sdk::LoadEmbodimentSpec(name);
    if (spec.kind == sdk::EmbodimentKind::kVideoOnly) continue;
    learning::decoders::DecoderOptions d;
    d.embed_dim = po.dim;
    d.chunk_size = spec.chunk_size;
    d.action_dim = spec.action_dim();
    d.num_classes = spec.discrete() ? int64_t(spec.discrete_actions.size()) : 0;
    // Each robot's own stream, from the seed and its name: adding a robot (a folder of
    // embodiments/) leaves the other robots' seeded weights as they were.
    torch::manual_seed(o.seed ^ (uint64_t{spec.id} << 20));
    learning::decoders::LatentDecoder decoder(d);
    m.decoders[name] = "decoders/" + name + ".pt";
    learning::decoders::SaveDecoder(decoder, m.Path(m.decoders[name]));
  }
  learning::policy::WriteManifest(m);
  std::printf("wrote %s: untrained policy (%zu words), decoders for %zu robots\n", o.out.c_str(),
              words.words().size(), m.decoders.size());
  return 0;
}

}  // namespace

void RegisterModels(CLI::App& app) {
  auto* models = app.add_subcommand("models", "Models folders: the server's and clients' weights");
  auto* sub = models->add_subcommand("init", "Write a folder of seeded, untrained weights");
  auto o = std::make_shared<InitOptions>();
  sub->add_option("--out", o->out, "the folder to write")->required();
  sub->add_option("--seed", o->seed, "seed of every weight")->capture_default_str();
  sub->add_flag("--force", o->force, "overwrite an existing folder");
  SetAction(sub, [o] { return Init(*o); });
}

}  // namespace anyact::tools
