// anyact train decoder | train bc: learning a robot's action chunks from demos.
// - `train decoder --models DIR --embodiment E`: the embodiment's action decoder (UniVLA III-C)
//   on the frozen policy's exported states, computed once per step of the demos.
// - `train bc --embodiment E --backbone FILE --out DIR`: direct behaviour cloning with the same
//   backbone, instruction encoder, transformer and head, trained end to end on the actions with no
//   latent tokens (the policy's token head is pinned to code 0, so it serves like any models
//   folder). With --train-backbone the backbone learns too, from frames with random shifts, and
//   the folder ships the trained one.
// - `train decoder --joint --out DIR`: the decoder and the policy fine-tuned together (UniVLA's
//   downstream fine-tuning), the latent-token cross-entropy kept beside the action loss, into a
//   new models folder with that robot's decoder only (the policy changed under the others).
// In every mode, continuous actions: L2 (--loss l1 for L1) on actions scaled to [-1, 1] by their
// 1st/99th percentiles (kept in the decoder); discrete ones: cross-entropy per step. L2 because
// the expert's short bursts (4 steps at full speed) are timed ambiguously from one frame: L1's
// conditional median is then 0, L2's mean moves the arm the right way.

#include <cstdio>
#include <filesystem>
#include <optional>

#include "core/error.h"
#include "core/progress.h"
#include "embodiments/sdk/embodiment_spec.h"
#include "learning/datasets/patch_features.h"
#include "learning/decoders/latent_decoder.h"
#include "learning/decoders/proprio_features.h"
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
namespace dec = learning::decoders;
namespace sdk = embodiments::sdk;

struct TrainActionsOptions {
  LoopOptions loop;
  bool bc = false;
  std::string models, backbone, embodiment;
  double fraction = 1.0;
  bool proprio = true;          // the head reads the robot's proprioception when its demos have it
  bool spatial = true;          // and a linear read-out of all visual embeddings
  bool joint = false;           // decoder: the policy learns with it, the token loss kept
  double token_weight = 1.0;    // joint: weight of the latent-token cross-entropy
  bool train_backbone = false;  // bc and joint: the backbone learns with the head, from frames
  int64_t shift = 8;            // and frames are shifted by up to this many pixels in training
  std::string loss = "l2";  // continuous actions: l2 or l1 on the scaled chunk (l2 measured better)
  int64_t hidden = 128;
  int64_t dim = 64, layers = 2, heads = 4, ff_dim = 128;  // bc's transformer, the policy's sizes
};

// The chunk as the decoder's target: [-1, 1] by the stored range (continuous) or class ids.
torch::Tensor Target(const torch::Tensor& chunk, const dec::LatentDecoder& d) {
  if (d->options().discrete()) return chunk.squeeze(-1).to(torch::kLong);
  const torch::Tensor lo = d->action_low(), span = (d->action_high() - lo).clamp_min(1e-6);
  return (2 * (chunk - lo) / span - 1).clamp(-1, 1);
}

torch::Tensor ActionLoss(const torch::Tensor& y, const torch::Tensor& target, bool discrete,
                         torch::Reduction::Reduction reduction = torch::Reduction::Mean,
                         const std::string& kind = "l1") {
  if (discrete) return torch::cross_entropy_loss(y.flatten(0, 1), target.flatten(), {}, reduction);
  if (kind == "l2") return torch::mse_loss(y, target, reduction);
  return torch::l1_loss(y, target, reduction);
}

// BC's history input: what the runner sends (sdk::TokenHistory), nothing in a demo's first k
// steps, then the tokens of k steps earlier: code 0s.
torch::Tensor PinnedHistory(const torch::Tensor& step, int64_t k, int64_t n) {
  return torch::where(step.lt(k).unsqueeze(1), torch::full({step.size(0), n}, pol::kNoHistory),
                      torch::zeros({step.size(0), n}, torch::kLong));
}

int Run(const TrainActionsOptions& o) {
  const std::string verb = o.bc ? "train bc" : "train decoder";
  Validate(verb, o.loop);
  const bool trains_trunk = o.bc || o.joint;
  if (!o.bc && !o.joint && o.train_backbone)
    throw core::ConfigError(verb, "--train-backbone", "on",
                            "needs --joint: a frozen policy keeps the backbone it was trained on");
  if (o.joint && o.loop.out.empty())
    throw core::ConfigError(verb, "--out", "", "names the models folder --joint writes");
  if (!o.joint && !o.bc && !o.loop.out.empty())
    throw core::ConfigError(verb, "--out", o.loop.out, "is for --joint; a decoder joins --models");
  if (o.joint && !(o.token_weight >= 0))
    throw core::ConfigError(verb, "--token-weight", std::to_string(o.token_weight), "must be >= 0");
  const sdk::EmbodimentSpec spec = sdk::LoadEmbodimentSpec(o.embodiment);
  if (spec.kind == sdk::EmbodimentKind::kVideoOnly)
    throw core::ConfigError(verb, "--embodiment", o.embodiment, "records no actions to learn");
  learning::lam::UseThreadsFor(learning::lam::ComputePhase::kTransformer, o.loop.threads);
  torch::manual_seed(o.loop.seed);
  const fs::path out(trains_trunk ? o.loop.out : o.models);
  const fs::path dir = out / "training" /
                       ((o.bc      ? "bc_"
                         : o.joint ? "joint_"
                                   : "decoder_") +
                        spec.name);
  pol::ModelManifest m;
  if (o.bc) {
    if (o.backbone.empty()) throw core::ConfigError(verb, "--backbone", "", "names backbone.pt");
    if (fs::exists(out / "manifest.yaml") && !o.loop.resume && !o.loop.force)
      throw core::ConfigError(verb, "--out", o.loop.out,
                              "is a models folder already; give --resume or --force");
  } else {
    m = pol::ReadManifest(o.models);
    if (!m.trained)
      throw core::ConfigError(verb, "--models", o.models, "holds an untrained (seeded) policy");
    if (o.joint && fs::exists(out) && fs::equivalent(out, o.models))
      throw core::ConfigError(verb, "--out", o.loop.out, "must differ from --models");
    if (o.joint && fs::exists(out / "manifest.yaml") && !o.loop.resume && !o.loop.force)
      throw core::ConfigError(verb, "--out", o.loop.out,
                              "is a models folder already; give --resume or --force");
  }
  const pol::ModelManifest source = m;
  const bool resuming = PrepareOut(verb, dir, o.loop.resume, o.loop.force);
  m.dir = out.string();
  if (o.bc) {
    fs::copy_file(o.backbone, out / m.backbone, fs::copy_options::overwrite_existing);
    learning::lam::WordTokenizer::Build(InstructionTexts()).Save(m.Path(m.words));
  }
  if (o.joint) {
    if (!resuming) {
      constexpr auto kOver = fs::copy_options::overwrite_existing;
      for (const std::string& f : {m.backbone, m.policy, m.words})
        fs::copy_file(source.Path(f), m.Path(f), kOver);
      if (fs::is_directory(source.Path("lam")))
        fs::copy(source.Path("lam"), m.Path("lam"), kOver | fs::copy_options::recursive);
    }
    m.decoders.clear();  // the others were trained on the policy this run changes
  }
  const auto words = learning::lam::WordTokenizer::Load(m.Path(m.words));
  std::string backbone_id = learning::BackboneId(m.Path(m.backbone));
  // A trained backbone starts from --backbone (or its checkpoint) and reads frames.
  TrainedBackbone backbone =
      !o.train_backbone
          ? TrainedBackbone()
          : TrainedBackbone(resuming ? (dir / "backbone.pt").string() : m.Path(m.backbone), o.shift,
                            verb);

  const pol::StepData data = LoadSteps(o.loop.data,
                                       {.backbone_id = backbone_id,
                                        .embodiment = spec.name,
                                        .labels = !o.bc,
                                        .chunk_size = spec.chunk_size,
                                        .fraction = o.fraction,
                                        .seed = o.loop.seed,
                                        .frame_size = backbone.frame_size()},
                                       words);
  for (const auto& [name, s] : data.summary())
    std::printf("%s: %s, %d demos (%d held out for validation), %lld steps\n", verb.c_str(),
                name.c_str(), s.demos, s.val_demos, static_cast<long long>(s.steps));
  if (data.action_dim() != (spec.discrete() ? 1 : spec.action_dim()))
    throw core::ConfigError(verb, "--data", o.loop.data.front(),
                            "actions of " + std::to_string(data.action_dim()) +
                                " values, spec.yaml of " + spec.name + " says " +
                                std::to_string(spec.action_dim()));

  // The trunk: BC's own, trained here, or the frozen policy whose states are computed once.
  pol::LatentPolicy trunk{nullptr};
  if (o.bc) {
    pol::PolicyOptions po;
    po.dim = o.dim, po.layers = o.layers, po.heads = o.heads, po.ff_dim = o.ff_dim;
    po.vocab_size = words.size();
    po.num_patches = backbone.on() ? backbone.num_patches() : data.num_patches();
    po.feature_dim = backbone.on() ? backbone.feature_dim() : data.feature_dim();
    trunk = resuming ? pol::LoadPolicy((dir / "trunk.pt").string()) : pol::LatentPolicy(po);
    trunk->PinTokensToZero();
  } else {
    trunk = pol::LoadPolicy(o.joint && resuming ? (dir / "trunk.pt").string() : m.Path(m.policy));
  }
  const int64_t n = trunk->options().num_tokens, p = trunk->options().num_patches;
  // The runner's history interval (sdk::TokenHistory), which BC's pinned history mirrors.
  const int64_t history_k = spec.FrameInterval(m.history_window_s);
  torch::Tensor visual, action;  // frozen trunk: S x P x d and S x N x d, fp16 as on the wire
  if (!trains_trunk) {
    torch::NoGradGuard no_grad;
    core::Progress progress("policy states", data.num_steps());
    std::vector<torch::Tensor> vs, as;
    for (int64_t i = 0; i < data.num_steps(); i += 256) {
      std::vector<int64_t> ids;
      for (int64_t j = i; j < std::min(data.num_steps(), i + 256); ++j) ids.push_back(j);
      const pol::StepBatch b = data.Gather(ids);
      const pol::PolicyOutput y =
          trunk->Generate(b.features, b.words, b.history, {.temperature = 0});
      vs.push_back(y.visual_embeddings.to(torch::kHalf));
      as.push_back(y.action_embeddings.to(torch::kHalf));
      progress.Update(ids.back() + 1);
    }
    visual = torch::cat(vs), action = torch::cat(as);
  }

  dec::DecoderOptions d;
  d.embed_dim = trunk->options().dim, d.hidden = o.hidden, d.chunk_size = spec.chunk_size;
  d.action_dim = spec.discrete() ? 1 : spec.action_dim();
  d.num_classes = spec.discrete() ? int64_t(spec.discrete_actions.size()) : 0;
  d.proprio_dim = o.proprio ? data.proprio_dim() : 0;
  d.axis_angle_at = d.proprio_dim > 0 ? spec.proprio_axis_angle_at : -1;
  d.num_visual = o.spatial ? p : 0;
  dec::LatentDecoder decoder =
      resuming ? dec::LoadDecoder((dir / "checkpoint.pt").string()) : dec::LatentDecoder(d);
  if (!resuming && !spec.discrete()) {
    torch::Tensor lo = data.ActionQuantile(0.01), hi = data.ActionQuantile(0.99);
    // A two-state value keeps its spec's two states: a rare one (a stop, 1% of the steps) would
    // fall outside the percentiles, and the decoder could never command it.
    for (int i = 0; i < spec.action_dim(); ++i) {
      if (!spec.actions[i].binary) continue;
      lo[i] = spec.actions[i].low;
      hi[i] = spec.actions[i].high;
    }
    decoder->SetActionRange(lo, hi);
  }
  if (!resuming && d.proprio_dim > 0) {
    const torch::Tensor pf = dec::ProprioFeatures(data.TrainProprio(), d.axis_angle_at);
    decoder->SetProprioStats(pf.mean(0), pf.std(0));
  }
  std::vector<torch::Tensor> params = decoder->parameters();
  if (trains_trunk)
    for (const auto& t : trunk->parameters())
      if (t.requires_grad()) params.push_back(t);
  for (const auto& t : backbone.parameters()) params.push_back(t);
  TrainLoop loop(verb + " " + spec.name, dir, o.loop, params, resuming);

  // Joint: teacher-forced on the labels in training (`logits` for the token loss); on the
  // greedy tokens in validation, as served.
  auto forward = [&](const std::vector<int64_t>& ids, const pol::StepBatch& b,
                     torch::Tensor* logits = nullptr) {
    if (!trains_trunk) {
      const torch::Tensor t = torch::tensor(ids);
      return decoder->forward(visual.index_select(0, t).to(torch::kFloat),
                              action.index_select(0, t).to(torch::kFloat), b.proprio);
    }
    const torch::Tensor features = backbone.Features(b);
    const int64_t rows = features.size(0);
    pol::PolicyOutput y;
    if (o.bc) {
      y = trunk->Export(features, b.words, PinnedHistory(b.step, history_k, n),
                        torch::zeros({rows, n}, torch::kLong));
    } else {
      const torch::Tensor tokens =
          logits ? b.tokens
                 : trunk->Generate(features, b.words, b.history, {.temperature = 0}).tokens;
      y = trunk->Export(features, b.words, b.history, tokens, logits);
    }
    return decoder->forward(y.visual_embeddings, y.action_embeddings, b.proprio);
  };
  const std::vector<int64_t> val = FirstSteps(data.val_steps());
  LoopHooks hooks;
  hooks.train_columns = {"loss"};
  if (o.joint) hooks.train_columns.push_back("token_cross_entropy");
  hooks.val_columns = {spec.discrete() ? "val_cross_entropy" : "val_l1",
                       spec.discrete() ? "val_accuracy" : "val_l1_first_step"};
  hooks.step = [&] {
    const std::vector<int64_t> ids = data.SampleTrain(o.loop.batch);
    const pol::StepBatch b = data.Gather(ids);
    torch::Tensor logits;
    torch::Tensor loss =
        ActionLoss(forward(ids, b, o.joint ? &logits : nullptr), Target(b.chunk, decoder),
                   spec.discrete(), torch::Reduction::Mean, o.loss);
    std::vector<double> row;
    if (o.joint) {
      const torch::Tensor ce = torch::cross_entropy_loss(logits.flatten(0, 1), b.tokens.flatten());
      loss = loss + o.token_weight * ce;
      row.push_back(ce.item<double>());
    }
    loss.backward();
    row.insert(row.begin(), loss.item<double>());
    return row;
  };
  hooks.validate = [&]() -> std::vector<double> {
    if (val.empty()) return {0, 0};
    torch::NoGradGuard no_grad;
    double total = 0, second = 0, count = 0;
    for (size_t i = 0; i < val.size(); i += 512) {
      const std::vector<int64_t> ids(val.begin() + i, val.begin() + std::min(val.size(), i + 512));
      const pol::StepBatch b = data.Gather(ids);
      const torch::Tensor y = forward(ids, b), target = Target(b.chunk, decoder);
      total += ActionLoss(y, target, spec.discrete(), torch::Reduction::Sum).item<double>();
      second += spec.discrete()
                    ? y.argmax(-1).eq(target).to(torch::kFloat).sum().item<double>()
                    : torch::l1_loss(y.select(1, 0), target.select(1, 0), torch::Reduction::Sum)
                              .item<double>() *
                          double(d.chunk_size);
      count += double(target.numel());
    }
    return {total / count, second / count};
  };
  hooks.save = [&](const fs::path& path) {
    dec::SaveDecoder(decoder, path.string());
    if (trains_trunk) pol::SavePolicy(trunk, (path.parent_path() / "trunk.pt").string());
    backbone.Save((path.parent_path() / "backbone.pt").string());
  };
  hooks.train_mode = [&] { decoder->train(), trunk->train(), backbone.Train(true); };
  hooks.eval_mode = [&] { decoder->eval(), trunk->eval(), backbone.Train(false); };
  const double wall = loop.Run(hooks);

  fs::create_directories(out / "decoders");
  m.decoders[spec.name] = "decoders/" + spec.name + ".pt";
  dec::SaveDecoder(decoder, m.Path(m.decoders[spec.name]));
  if (backbone.on()) {
    backbone.Save(m.Path(m.backbone));
    backbone_id = learning::BackboneId(m.Path(m.backbone));
  }
  if (o.joint) {
    pol::SavePolicy(trunk, m.Path(m.policy));
    m.version = source.version + "-joint-" + spec.name;
    m.note = "the policy of " + source.dir + " fine-tuned with " + spec.name +
             "'s decoder by `anyact train decoder --joint` (decoders/" + spec.name +
             ".yaml); only that robot's decoder fits it";
  }
  if (o.bc) {
    pol::SavePolicy(trunk, m.Path(m.policy));
    m.trained = true, m.seed = o.loop.seed;
    m.version = "bc-" + spec.name + "-s" + std::to_string(o.loop.seed) + "-" +
                std::to_string(o.loop.steps) + (backbone.on() ? "-e2e" : "");
    m.note = "direct behaviour cloning by `anyact train bc` (bc_" + spec.name +
             ".yaml): its latent tokens are always 0 and carry nothing";
  }
  pol::WriteManifest(m);
  ModelRecord r = MakeRecord(o.bc ? "bc" : "decoder", o.loop, loop.step(), wall);
  r.settings.emplace_back("embodiment", spec.name);
  r.settings.emplace_back("fraction", std::to_string(o.fraction));
  r.settings.emplace_back("demos", std::to_string(data.summary().at(spec.name).demos));
  r.settings.emplace_back("chunk_size", std::to_string(spec.chunk_size));
  r.settings.emplace_back("proprio_dim", std::to_string(d.proprio_dim));
  r.settings.emplace_back("spatial_readout", d.num_visual > 0 ? "yes" : "no");
  if (!spec.discrete()) r.settings.emplace_back("loss", o.loss);
  if (o.joint)
    r.settings.emplace_back("joint",
                            "policy fine-tuned, token weight " + std::to_string(o.token_weight));
  r.settings.emplace_back("backbone", backbone.on()
                                          ? "trained here, shift " + std::to_string(o.shift)
                                          : std::string("frozen"));
  r.settings.emplace_back("backbone_id", backbone_id);
  AddMetrics(hooks.val_columns, loop.last_val(), &r);
  const fs::path record =
      o.bc ? out / ("bc_" + spec.name + ".yaml") : out / "decoders" / (spec.name + ".yaml");
  WriteModelRecord(record, r);
  std::printf("\n| embodiment | steps | wall s | %s | %s |\n|---|---|---|---|---|\n",
              hooks.val_columns[0].c_str(), hooks.val_columns[1].c_str());
  std::printf("| %s | %lld | %.0f | %.4f | %.4f |\n", spec.name.c_str(),
              static_cast<long long>(loop.step()), wall, loop.last_val()[0], loop.last_val()[1]);
  std::printf("wrote %s and %s; curves in %s\n", m.Path(m.decoders[spec.name]).c_str(),
              record.c_str(), (dir / "losses.png").c_str());
  return 0;
}

void AddCommon(CLI::App* sub, TrainActionsOptions* o) {
  AddLoopOptions(sub, &o->loop);
  sub->add_option("--embodiment", o->embodiment, "the robot whose actions are learned")->required();
  sub->add_option("--fraction", o->fraction, "share of its demos to learn from (data efficiency)")
      ->capture_default_str()
      ->check(CLI::Range(1e-6, 1.0));
  sub->add_option("--hidden", o->hidden, "the head's hidden width")
      ->capture_default_str()
      ->check(CLI::Range(1, 65536));
  sub->add_option("--loss", o->loss, "continuous actions' training loss (validation reports L1)")
      ->check(CLI::IsMember({"l1", "l2"}))
      ->capture_default_str();
  sub->add_flag("!--no-spatial", o->spatial,
                "attention pooling only, no linear read-out of all visual embeddings");
  sub->add_flag("!--no-proprio", o->proprio,
                "the head ignores the robot's proprioception (default: reads it when recorded)");
  sub->add_flag("--train-backbone", o->train_backbone,
                "bc, or decoder with --joint: the backbone learns too, from frames (the folder "
                "ships the trained one)");
  sub->add_option("--shift", o->shift, "with --train-backbone: random shifts of up to this many px")
      ->capture_default_str();
}

}  // namespace

void RegisterTrainActions(CLI::App* train) {
  auto o = std::make_shared<TrainActionsOptions>();
  auto* sub =
      train->add_subcommand("decoder", "Train a robot's action decoder on the frozen policy");
  AddCommon(sub, o.get());
  sub->add_option("--models", o->models,
                  "the models folder of `train policy`; written in place, unless --joint")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_flag("--joint", o->joint,
                "fine-tune the policy with the decoder, keeping the latent-token loss");
  sub->add_option("--out", o->loop.out, "with --joint: the new models folder to write");
  sub->add_option("--token-weight", o->token_weight, "with --joint: the token loss's weight")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  SetAction(sub, [o] { return Run(*o); });

  auto b = std::make_shared<TrainActionsOptions>();
  b->bc = true;
  auto* bc = train->add_subcommand("bc", "Train direct behaviour cloning (no latent actions)");
  AddCommon(bc, b.get());
  bc->add_option("--out", b->loop.out, "the models folder to write")->required();
  bc->add_option("--backbone", b->backbone, "the frozen backbone (a LAM's or models' backbone.pt)")
      ->required()
      ->check(CLI::ExistingFile);
  bc->add_option("--dim", b->dim, "transformer width")
      ->capture_default_str()
      ->check(CLI::Range(1, 65536));
  bc->add_option("--layers", b->layers, "transformer layers")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  SetAction(bc, [b] { return Run(*b); });
}

}  // namespace anyact::tools
