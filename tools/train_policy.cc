// anyact train policy --lam DIR --data A.h5 ... --out MODELS: the generalist policy (UniVLA
// section III-B). From every labelled, feature-cached demo of every embodiment it learns to
// predict the step's 4 latent tokens (cross-entropy, teacher forcing) from the patch features,
// the instruction and, half of the time, the previous latent action. --out becomes a models
// folder: the backbone (the LAM's unless --backbone; trained here too with --train-backbone,
// from frames), the vocabulary, policy.pt, policy.yaml and the manifest; the
// decoders follow with `train decoder`.

#include <cstdio>
#include <filesystem>
#include <optional>

#include "core/error.h"
#include "core/log.h"
#include "core/progress.h"
#include "learning/datasets/patch_features.h"
#include "learning/lam/lam_blocks.h"
#include "learning/lam/lam_folder.h"
#include "learning/lam/torch_threads.h"
#include "learning/policy/latent_policy.h"
#include "learning/policy/model_folder.h"
#include "learning/policy/step_data.h"
#include "tools/instruction_texts.h"
#include "tools/train_loop.h"
#include "tools/trained_backbone.h"
#include "tools/verbs.h"

namespace anyact::tools {
namespace {

namespace fs = std::filesystem;
namespace pol = learning::policy;

struct TrainPolicyOptions {
  LoopOptions loop;
  std::string lam;
  std::string backbone;         // empty: the LAM's
  bool train_backbone = false;  // the backbone learns with the policy, from frames
  int64_t shift = 8;            // random-shift pixels when it does
  int64_t dim = 64, layers = 2, heads = 4, ff_dim = 128;
  double history_share = 0.5;  // batches with the previous latent action present
};

// The step's history tokens, hidden (kNoHistory) for a random 1 - share of the rows.
torch::Tensor DropHistory(const torch::Tensor& history, double share) {
  const torch::Tensor keep = torch::rand({history.size(0), 1}).lt(share);
  return torch::where(keep, history, torch::full_like(history, pol::kNoHistory));
}

int Run(const TrainPolicyOptions& o) {
  Validate("train policy", o.loop);
  if (!(o.history_share >= 0 && o.history_share <= 1))
    throw core::ConfigError("train policy", "--history-share", std::to_string(o.history_share),
                            "must be in [0, 1]");
  const fs::path out(o.loop.out), dir = out / "training" / "policy";
  const fs::path lam_backbone =
      o.backbone.empty() ? fs::path(o.lam) / "backbone.pt" : fs::path(o.backbone);
  if (!fs::exists(lam_backbone))
    throw core::ConfigError("train policy", o.backbone.empty() ? "--lam" : "--backbone",
                            o.backbone.empty() ? o.lam : o.backbone, "has no backbone.pt");
  // Clients derive the history's k from window_s and the robot's rate, a navigation step counting
  // as 1 s (EmbodimentSpec::FrameInterval); labels made at another navigation rate would not match.
  const learning::lam::FramePairParams pairs = learning::lam::ReadPairParams(o.lam);
  if (pairs.discrete_rate_hz != 1.0)
    throw core::ConfigError(o.lam + "/train_config.yaml", "nav_rate_hz",
                            std::to_string(pairs.discrete_rate_hz),
                            "clients take a navigation step as 1 s; label with a LAM at rate 1");
  const bool resuming = PrepareOut("train policy", dir, o.loop.resume, o.loop.force);
  learning::lam::UseThreadsFor(learning::lam::ComputePhase::kTransformer, o.loop.threads);
  torch::manual_seed(o.loop.seed);

  // The models folder: the LAM's backbone and the one vocabulary of every instruction.
  pol::ModelManifest m;
  if (fs::exists(out / "manifest.yaml")) m = pol::ReadManifest(out.string());
  m.dir = out.string();
  fs::copy_file(lam_backbone, out / m.backbone, fs::copy_options::overwrite_existing);
  const auto words = learning::lam::WordTokenizer::Build(InstructionTexts());
  words.Save(m.Path(m.words));
  std::string backbone_id = learning::BackboneId(m.Path(m.backbone));
  TrainedBackbone backbone =
      !o.train_backbone
          ? TrainedBackbone()
          : TrainedBackbone(resuming ? (dir / "backbone.pt").string() : m.Path(m.backbone), o.shift,
                            "train policy");

  pol::PolicyOptions po;
  po.dim = o.dim, po.layers = o.layers, po.heads = o.heads, po.ff_dim = o.ff_dim;
  po.vocab_size = words.size();
  const pol::StepData data = LoadSteps(o.loop.data,
                                       {.backbone_id = backbone_id,
                                        .seed = o.loop.seed,
                                        .max_words = po.max_words,
                                        .frame_size = backbone.frame_size()},
                                       words);
  po.num_patches = backbone.on() ? backbone.num_patches() : data.num_patches();
  po.feature_dim = backbone.on() ? backbone.feature_dim() : data.feature_dim();
  std::printf("| embodiment | demos | validation demos | steps |\n|---|---|---|---|\n");
  for (const auto& [name, s] : data.summary())
    std::printf("| %s | %d | %d | %lld |\n", name.c_str(), s.demos, s.val_demos,
                static_cast<long long>(s.steps));

  pol::LatentPolicy policy =
      resuming ? pol::LoadPolicy((dir / "checkpoint.pt").string()) : pol::LatentPolicy(po);
  std::vector<torch::Tensor> params = policy->parameters();
  for (const auto& t : backbone.parameters()) params.push_back(t);
  TrainLoop loop("train policy", dir, o.loop, params, resuming);
  // Validation: up to 4096 held-out steps, with their history, in a fixed order.
  const std::vector<int64_t> val = FirstSteps(data.val_steps());
  LoopHooks hooks;
  hooks.train_columns = {"loss"};
  hooks.val_columns = {"val_loss", "val_token_accuracy", "val_step_accuracy"};
  hooks.step = [&] {
    const pol::StepBatch b = data.Gather(data.SampleTrain(o.loop.batch));
    const torch::Tensor logits = policy->Logits(backbone.Features(b), b.words,
                                                DropHistory(b.history, o.history_share), b.tokens);
    const torch::Tensor loss = torch::cross_entropy_loss(logits.flatten(0, 1), b.tokens.flatten());
    loss.backward();
    return std::vector<double>{loss.item<double>()};
  };
  hooks.validate = [&]() -> std::vector<double> {
    if (val.empty()) return {0, 0, 0};
    torch::NoGradGuard no_grad;
    double loss = 0, tokens = 0, steps = 0;
    for (size_t i = 0; i < val.size(); i += 512) {
      const std::vector<int64_t> ids(val.begin() + i, val.begin() + std::min(val.size(), i + 512));
      const pol::StepBatch b = data.Gather(ids);
      const torch::Tensor logits =
          policy->Logits(backbone.Features(b), b.words, b.history, b.tokens);
      loss += torch::cross_entropy_loss(logits.flatten(0, 1), b.tokens.flatten(), {},
                                        torch::Reduction::Sum)
                  .item<double>();
      const torch::Tensor right = logits.argmax(-1).eq(b.tokens);
      tokens += right.sum().item<double>();
      steps += right.all(1).sum().item<double>();
    }
    const double n = double(val.size()), t = n * double(po.num_tokens);
    return {loss / t, tokens / t, steps / n};
  };
  hooks.save = [&](const fs::path& p) {
    pol::SavePolicy(policy, p.string());
    backbone.Save((p.parent_path() / "backbone.pt").string());
  };
  hooks.train_mode = [&] { policy->train(), backbone.Train(true); };
  hooks.eval_mode = [&] { policy->eval(), backbone.Train(false); };
  const double wall = loop.Run(hooks);

  pol::SavePolicy(policy, m.Path(m.policy));
  if (backbone.on()) {
    backbone.Save(m.Path(m.backbone));
    backbone_id = learning::BackboneId(m.Path(m.backbone));
  }
  m.trained = true;
  m.seed = o.loop.seed;
  m.history_window_s = pairs.window_s;  // what the labels used
  m.version = "policy-s" + std::to_string(o.loop.seed) + "-" + std::to_string(loop.step());
  m.note = "trained by `anyact train policy` (policy.yaml); decoders by `anyact train decoder`";
  pol::WriteManifest(m);
  ModelRecord r = MakeRecord("policy", o.loop, loop.step(), wall);
  for (const auto& [k, v] :
       {std::pair{"dim", o.dim}, {"layers", o.layers}, {"heads", o.heads}, {"ff_dim", o.ff_dim}})
    r.settings.emplace_back(k, std::to_string(v));
  r.settings.emplace_back("history_share", std::to_string(o.history_share));
  r.settings.emplace_back("lam", fs::absolute(o.lam).lexically_normal().string());
  r.settings.emplace_back("backbone", backbone.on()
                                          ? "trained here, shift " + std::to_string(o.shift)
                                          : std::string("frozen"));
  r.settings.emplace_back("backbone_id", backbone_id);
  AddMetrics(hooks.val_columns, loop.last_val(), &r);
  WriteModelRecord(out / "policy.yaml", r);
  std::printf(
      "\n| steps | wall s | parameters | val loss | val token accuracy | val step accuracy |\n"
      "|---|---|---|---|---|---|\n| %lld | %.0f | %lld | %.4f | %.3f | %.3f |\n",
      static_cast<long long>(loop.step()), wall,
      static_cast<long long>(learning::lam::CountParameters(*policy)), loop.last_val()[0],
      loop.last_val()[1], loop.last_val()[2]);
  std::printf(
      "wrote %s/{policy.pt,policy.yaml,backbone.pt,words.txt,manifest.yaml}, curves in %s\n",
      o.loop.out.c_str(), (dir / "losses.png").c_str());
  return 0;
}

}  // namespace

void RegisterTrainPolicy(CLI::App* train) {
  auto o = std::make_shared<TrainPolicyOptions>();
  auto* sub = train->add_subcommand("policy", "Train the generalist latent-action policy");
  AddLoopOptions(sub, &o->loop);
  sub->add_option("--out", o->loop.out, "the models folder to write")->required();
  sub->add_option("--lam", o->lam, "the `train lam` stage-2 folder that labelled the data")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--backbone", o->backbone, "the backbone (default: the LAM's backbone.pt)")
      ->check(CLI::ExistingFile);
  sub->add_flag(
      "--train-backbone", o->train_backbone,
      "train the backbone with the policy, from frames (the folder ships the trained one)");
  sub->add_option("--shift", o->shift, "with --train-backbone: random shifts of up to this many px")
      ->capture_default_str();
  sub->add_option("--dim", o->dim, "transformer width")
      ->capture_default_str()
      ->check(CLI::Range(1, 65536));
  sub->add_option("--layers", o->layers, "transformer layers")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  sub->add_option("--heads", o->heads, "attention heads")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  sub->add_option("--ff-dim", o->ff_dim, "feed-forward width")
      ->capture_default_str()
      ->check(CLI::Range(1, 1048576));
  sub->add_option("--history-share", o->history_share,
                  "share of training rows that see the previous latent action")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  SetAction(sub, [o] { return Run(*o); });
}

}  // namespace anyact::tools
