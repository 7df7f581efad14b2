// anyact train lam: trains UniVLA's latent action model on the frames of HDF5 datasets (never
// their actions). Stage 1 pre-trains the patch backbone (unless --backbone) and learns the
// language-conditioned, task-irrelevant codebook; stage 2 starts from a stage-1 folder, freezes
// that codebook and learns the task-centric one. Writes lam.pt, backbone.pt, vocab.txt,
// losses.csv and a resumable checkpoint to --out.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include <torch/torch.h>

#include "core/error.h"
#include "core/log.h"
#include "core/progress.h"
#include "learning/lam/lam_folder.h"
#include "learning/lam/latent_action_model.h"
#include "learning/lam/lr_schedule.h"
#include "learning/lam/pair_dataset.h"
#include "learning/lam/patch_backbone.h"
#include "learning/lam/token_probe.h"
#include "learning/lam/torch_threads.h"
#include "learning/lam/word_tokenizer.h"
#include "tools/line_plot.h"
#include "tools/train_lam_options.h"
#include "tools/train_loop.h"
#include "tools/training_run.h"
#include "tools/verbs.h"

namespace anyact::tools {
namespace {

namespace fs = std::filesystem;
using namespace anyact::learning::lam;

// The size flags, which a stage 2 or a resumed run takes from the model it continues.
struct SizeFlag {
  const char* flag;
  int64_t TrainLamOptions::*value;
  int64_t LamOptions::*model;
};
constexpr SizeFlag kSizeFlags[] = {
    {"--model-dim", &TrainLamOptions::model_dim, &LamOptions::model_dim},
    {"--blocks", &TrainLamOptions::blocks, &LamOptions::encoder_blocks},
    {"--heads", &TrainLamOptions::heads, &LamOptions::heads},
    {"--queries", &TrainLamOptions::queries, &LamOptions::num_queries},
    {"--codes", &TrainLamOptions::codes, &LamOptions::num_codes}};

// A stage 2 or a resumed run keeps its model's sizes; a size flag that disagrees is refused.
void AdoptSizes(const LamOptions& m, TrainLamOptions* o) {
  for (const SizeFlag& f : kSizeFlags) {
    if (o->given.contains(f.flag) && o->*f.value != m.*f.model) {
      throw core::ConfigError("train lam", f.flag, std::to_string(o->*f.value),
                              "the model it continues has " + std::to_string(m.*f.model));
    }
    o->*f.value = m.*f.model;
  }
  if (m.stage == 1) {
    if (o->stage != 2) return;
    // A new stage 2: its TC sizes from the flags, else stage 1's (LamOptions decides which).
    LamOptions s2 = m;
    s2.stage = 2, s2.tc_queries = o->tc_queries, s2.tc_codes = o->tc_codes;
    o->tc_queries = s2.TcQueries(), o->tc_codes = s2.TcCodes();
    return;
  }
  for (const auto& [flag, value, has] : {std::tuple{"--tc-queries", &o->tc_queries, m.TcQueries()},
                                         {"--tc-codes", &o->tc_codes, m.TcCodes()}}) {
    if (*value > 0 && *value != has) {
      throw core::ConfigError("train lam", flag, std::to_string(*value),
                              "the model it continues has " + std::to_string(has));
    }
    *value = has;
  }
}

void SetLearningRate(torch::optim::AdamW& opt, double lr) {
  for (auto& group : opt.param_groups())
    static_cast<torch::optim::AdamWOptions&>(group.options()).lr(lr);
}

std::unique_ptr<Backbone> PretrainBackbone(const PairDataset& data, const TrainLamOptions& o,
                                           const std::string& path) {
  PatchAutoencoder ae(PatchBackboneOptions{});
  torch::optim::AdamW opt(ae->parameters(), torch::optim::AdamWOptions(1e-3).weight_decay(0.01));
  core::Progress progress("backbone pretraining", o.backbone_steps);
  float loss = 0;
  for (int64_t step = 1; step <= o.backbone_steps; ++step) {
    opt.zero_grad();
    torch::Tensor l = ae->PretrainLoss(data.SampleFrames(o.backbone_batch));
    l.backward();
    opt.step();
    loss = l.item<float>();
    progress.Update(step);
  }
  core::LogInfo("backbone: masked reconstruction MSE {:.5f} after {} steps, {} parameters", loss,
                o.backbone_steps, CountParameters(*ae->encoder()));
  SavePatchEncoder(ae->encoder(), path);
  return MakeBackbone(ae->encoder());
}

// losses.png: the curves of losses.csv (a resumed run's rows included).
void PlotLosses(const fs::path& out) {
  const auto c = ReadCsvColumns((out / "losses.csv").string(),
                                {"step", "loss", "recon", "vq_ti", "vq_tc", "perplexity_ti",
                                 "codes_used_ti", "perplexity_tc", "codes_used_tc"});
  const bool stage2 = std::any_of(c[8].begin(), c[8].end(), [](double v) { return v > 0; });
  Panel loss{"losses (log scale)",
             true,
             {{"total", c[0], c[1]}, {"feature MSE", c[0], c[2]}, {"VQ stage 1", c[0], c[3]}}};
  Panel ppl{"codebook perplexity", false, {{"stage 1", c[0], c[5]}}};
  Panel used{"codes in use per log window", false, {{"stage 1", c[0], c[6]}}};
  if (stage2) {
    loss.series.push_back({"VQ stage 2", c[0], c[4]});
    ppl.series.push_back({"stage 2", c[0], c[7]});
    used.series.push_back({"stage 2", c[0], c[8]});
  }
  WritePlot((out / "losses.png").string(), {loss, ppl, used});
}

// Every pair's stage-1 code ids from a frozen_ti_encoder model's frozen copy, in pair order.
torch::Tensor FrozenStageOneIds(LatentActionModel& model, const PairDataset& data,
                                const WordTokenizer* words, int64_t max_words) {
  core::Progress progress("frozen stage-1 tokens", data.num_pairs());
  std::vector<torch::Tensor> parts;
  for (const std::vector<int64_t>& ids : data.InOrder(256)) {
    const PairDataset::Batch b = data.Gather(ids, words, max_words);
    parts.push_back(model->StageOneIds(b.o_t, b.o_tk, b.words));
    progress.Update(ids.back() + 1);
  }
  return torch::cat(parts);
}

int Run(TrainLamOptions o) {
  Validate(o);
  UseThreadsFor(ComputePhase::kConvolution, o.threads);
  torch::manual_seed(o.seed);
  const fs::path out(o.out);
  const bool resuming = PrepareOut("train lam", out, o.resume, o.force);
  const fs::path init = resuming ? out : fs::path(o.init);

  // Stage 2 starts from a language-conditioned stage-1 model: checked before any data is read.
  // Both it and a resumed checkpoint keep their own target (features or pixels).
  LatentActionModel stage1{nullptr}, resumed{nullptr};
  if (o.stage == 2 && !resuming) {
    stage1 = LoadLam((init / "lam.pt").string());
    if (stage1->options().stage != 1 || !stage1->options().language)
      throw core::ConfigError("train lam", "--init", o.init, "is not a stage-1 UniVLA model");
  }
  if (resuming) {
    resumed = LoadLam((out / "checkpoint.pt").string());
    if (resumed->options().stage != o.stage) {
      throw core::ConfigError(
          "train lam", "--stage", std::to_string(o.stage),
          "the checkpoint in --out is stage " + std::to_string(resumed->options().stage));
    }
  }
  const LatentActionModel& earlier = resuming ? resumed : stage1;
  if (earlier) AdoptSizes(earlier->options(), &o);
  // A resumed stage 2 keeps the init its first run recorded (`lam curves` chains the two).
  const std::string init_folder = resuming       ? ReadInitFolder(out.string())
                                  : o.stage != 2 ? std::string()
                                                 : fs::absolute(init).lexically_normal().string();
  WriteTrainConfig(o, init_folder, out / "train_config.yaml");
  const bool pixels = earlier ? earlier->options().target_dim > 0 : o.target == "pixels";

  // The backbone decides the frame size. Stage 2 and a resumed run keep the folder's backbone
  // (the features must be those the model was trained on); stage 1 takes --backbone or
  // pretrains one here.
  std::unique_ptr<Backbone> backbone;
  const fs::path backbone_file = out / "backbone.pt";
  auto copy_backbone = [&](const fs::path& from) {
    if (!fs::exists(backbone_file) || !fs::equivalent(from, backbone_file))
      fs::copy_file(from, backbone_file, fs::copy_options::overwrite_existing);
  };
  if (resuming || o.stage == 2) {
    copy_backbone(init / "backbone.pt");
    backbone = LoadBackbone(backbone_file.string());
  } else if (!o.backbone.empty()) {
    copy_backbone(o.backbone);
    backbone = LoadBackbone(backbone_file.string());
  }
  const int64_t image_size = backbone ? backbone->image_size() : PatchBackboneOptions{}.image_size;

  FramePairParams pp;
  pp.window_s = o.window_s;
  pp.discrete_rate_hz = o.nav_rate_hz;
  pp.stride = o.stride;
  PairDataset data = [&] {
    std::optional<core::Progress> progress;  // the total is known once the files are open
    return PairDataset::Load(o.data, pp, image_size, [&](int64_t d, int64_t total) {
      if (!progress) progress.emplace("read demos", total);
      progress->Update(d);
    });
  }();
  std::printf(
      "| embodiment | rate Hz | k | episodes | frames | pairs |\n|---|---|---|---|---|---|\n");
  for (const auto& [name, s] : data.Summary()) {
    std::printf("| %s | %s | %d | %d | %lld | %lld |\n", name.c_str(),
                s.rate_hz > 0 ? std::to_string(s.rate_hz).c_str() : "discrete", s.k, s.episodes,
                static_cast<long long>(s.frames), static_cast<long long>(s.pairs));
  }
  if (data.num_pairs() == 0)
    throw core::ConfigError("train lam", "--data", o.data.front(), "no frame pairs");
  if (!backbone) backbone = PretrainBackbone(data, o, backbone_file.string());
  {
    core::Progress progress("backbone features", data.num_frames());
    data.ComputeFeatures(*backbone, 64, pixels, [&](int64_t d, int64_t) { progress.Update(d); });
  }

  // Model and vocabulary.
  const bool language = o.stage == 1 && o.variant == "univla";
  WordTokenizer tok;
  LatentActionModel model{nullptr};
  const auto grid = static_cast<int64_t>(std::lround(std::sqrt(backbone->num_patches())));
  if (resuming) {
    model = resumed;
  } else if (o.stage == 2) {
    model = MakeStage2(stage1, o.ti_encoder != "shared", o.tc_init == "fresh", o.tc_queries,
                       o.tc_codes);
  } else {
    LamOptions lo;
    lo.language = language;
    lo.feature_dim = backbone->feature_dim(), lo.num_patches = backbone->num_patches();
    lo.model_dim = o.model_dim, lo.heads = o.heads, lo.ff_dim = 2 * o.model_dim;
    lo.encoder_blocks = lo.decoder_blocks = o.blocks;
    lo.num_queries = o.queries, lo.num_codes = o.codes, lo.code_dim = o.code_dim;
    lo.dead_after_batches = o.dead_after, lo.max_words = o.max_words;
    if (pixels) {
      const int64_t patch = backbone->image_size() / grid;
      if (grid * grid != backbone->num_patches() || patch * grid != backbone->image_size()) {
        throw core::ConfigError("train lam", "--target", o.target,
                                "needs a square patch grid that divides the frame size");
      }
      lo.target_dim = 3 * patch * patch;
    }
    if (language) tok = WordTokenizer::Build(data.Instructions());
    lo.vocab_size = tok.size();
    model = LatentActionModel(lo);
  }
  if (model->options().ReadsWords()) {
    if (resuming || o.stage == 2) tok = WordTokenizer::Load((init / "vocab.txt").string());
    tok.Save((out / "vocab.txt").string());
  }
  const WordTokenizer* words = model->options().ReadsWords() ? &tok : nullptr;
  const LamOptions& mo = model->options();
  torch::optim::AdamW opt(model->TrainableParameters(),
                          torch::optim::AdamWOptions(o.lr).weight_decay(o.weight_decay));
  int64_t step = 0;
  if (resuming) {
    torch::load(opt, (out / "optimizer.pt").string());
    step = ReadStep(out / "step.txt");
    std::printf("train lam: resuming %s from step %lld of %lld\n", o.out.c_str(),
                static_cast<long long>(step), static_cast<long long>(o.steps));
    KeepCsvRowsUpTo(out / "losses.csv", step);  // rows after the checkpoint will be redone
    if (!LoadRngState(out / "rng.pt")) {
      torch::manual_seed(o.seed + static_cast<uint64_t>(step));  // other batches, still seeded
    }
  }
  core::LogInfo("lam stage {}{}: {} parameters, {} trainable; {} pairs; backbone {} ({} x {})",
                mo.stage,
                mo.UsesLanguage()      ? " with language"
                : mo.frozen_ti_encoder ? " (frozen stage-1 encoder for the TI tokens)"
                                       : "",
                CountParameters(*model), CountParameters(*model, true), data.num_pairs(),
                backbone->name(), backbone->num_patches(), backbone->feature_dim());

  UseThreadsFor(ComputePhase::kTransformer, o.threads);
  // A frozen stage-1 encoder's tokens never change: made once per pair here, not at every step
  // (its VQ terms are then not computed: the vq_ti column reads 0).
  const torch::Tensor ti_ids =
      mo.frozen_ti_encoder ? FrozenStageOneIds(model, data, words, mo.max_words) : torch::Tensor();
  // Training, with a CSV row per log window and a checkpoint every checkpoint_every steps.
  std::ofstream csv(out / "losses.csv", resuming ? std::ios::app : std::ios::trunc);
  if (!resuming) {
    csv << "step,loss,recon,vq_ti,vq_tc,perplexity_ti,codes_used_ti,perplexity_tc,codes_used_tc,"
           "lr,steps_per_s\n";
  }
  auto checkpoint = [&](int64_t s) {
    SaveLam(model, (out / "checkpoint.pt").string());
    torch::save(opt, (out / "optimizer.pt").string());
    SaveRngState(out / "rng.pt");
    WriteStep(out / "step.txt", s);
    PlotLosses(out);
  };
  model->train();
  CodeUsage ti(mo.num_codes), tc(mo.TcCodes());
  double sum[4] = {0, 0, 0, 0};
  int64_t window = 0;
  const auto start = std::chrono::steady_clock::now();
  auto window_start = start;
  const int64_t first_step = step;
  const LrSchedule schedule{.base = o.lr,
                            .warmup = o.warmup,
                            .total = o.steps,
                            .kind = LrSchedule::KindFromName(o.lr_schedule, "--lr-schedule")};
  {
    // Counts this run's steps only, so the rate and eta stay right after --resume.
    core::Progress progress("train lam stage " + std::to_string(mo.stage),
                            std::max<int64_t>(o.steps - first_step, 0));
    while (step < o.steps) {
      ++step;
      const double lr = schedule.At(step);
      SetLearningRate(opt, lr);
      const PairDataset::Batch b = data.Sample(o.batch, words, mo.max_words);
      opt.zero_grad();
      const LamOutput res = model->forward(
          b.o_t, b.o_tk, b.words, pixels ? data.PixelTargets(b.pair_ids, grid) : torch::Tensor(),
          ti_ids.defined() ? ti_ids.index_select(0, torch::tensor(b.pair_ids)) : torch::Tensor());
      res.loss.backward();
      torch::nn::utils::clip_grad_norm_(model->TrainableParameters(), o.clip);
      opt.step();
      sum[0] += res.loss.item<double>(), sum[1] += res.recon_loss.item<double>();
      sum[2] += res.ti.loss.item<double>(), sum[3] += res.tc ? res.tc->loss.item<double>() : 0;
      ti.Merge(UsageOf(res.ti.indices, mo.num_codes));
      if (res.tc) tc.Merge(UsageOf(res.tc->indices, mo.TcCodes()));
      ++window;
      if (step % o.log_every == 0 || step == o.steps) {
        const auto now = std::chrono::steady_clock::now();
        const double secs = std::chrono::duration<double>(now - window_start).count();
        const double w = static_cast<double>(window);
        csv << step << ',' << sum[0] / w << ',' << sum[1] / w << ',' << sum[2] / w << ','
            << sum[3] / w << ',' << ti.Perplexity() << ',' << ti.InUse() << ',' << tc.Perplexity()
            << ',' << tc.InUse() << ',' << lr << ',' << w / secs << '\n';
        csv.flush();
        ti = CodeUsage(mo.num_codes), tc = CodeUsage(mo.TcCodes());
        std::fill(std::begin(sum), std::end(sum), 0.0);
        window = 0;
        window_start = now;
      }
      if (step % o.checkpoint_every == 0) checkpoint(step);
      progress.Update(step - first_step);
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  checkpoint(step);
  SaveLam(model, (out / "lam.pt").string());

  // Every pair labelled in eval mode: reconstruction, code usage and the probes.
  const PairLabels labels = LabelPairs(model, data, words);
  const CodeUsage all_ti = UsageOf(labels.ti, mo.num_codes);
  const CodeUsage all_tc =
      labels.tc.defined() ? UsageOf(labels.tc, mo.TcCodes()) : CodeUsage(mo.TcCodes());
  const double rate = static_cast<double>(step - first_step) / std::max(wall, 1e-9);
  std::printf(
      "\n| stage | steps | wall s | steps/s | parameters | trainable | recon MSE | copy-o_t MSE | "
      "perplexity TI | codes TI | perplexity TC | codes TC |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::printf(
      "| %d | %lld | %.1f | %.2f | %lld | %lld | %.5f | %.5f | %.2f | %lld/%lld | %.2f | %lld |\n",
      mo.stage, static_cast<long long>(step - first_step), wall, rate,
      static_cast<long long>(CountParameters(*model)),
      static_cast<long long>(CountParameters(*model, true)), labels.recon, labels.copy,
      all_ti.Perplexity(), static_cast<long long>(all_ti.InUse()),
      static_cast<long long>(mo.num_codes), all_tc.Perplexity(),
      static_cast<long long>(all_tc.InUse()));
  if (o.probe) std::printf("%s", ProbeTable(data, labels, mo).c_str());
  std::printf(
      "\nwrote %s/{lam.pt,backbone.pt,losses.csv,losses.png,train_config.yaml%s}; %lld pairs "
      "labelled\n",
      o.out.c_str(), words ? ",vocab.txt" : "", static_cast<long long>(data.num_pairs()));
  return 0;
}

}  // namespace

void RegisterTrainLam(CLI::App& app) {
  CLI::App* train = nullptr;
  for (CLI::App* s : app.get_subcommands([](CLI::App* a) { return a->get_name() == "train"; }))
    train = s;
  if (!train) train = app.add_subcommand("train", "Train models")->require_subcommand(1);
  auto o = std::make_shared<TrainLamOptions>();
  auto* sub = train->add_subcommand("lam", "Train the latent action model (stage 1 or 2)");
  AddTrainLamOptions(sub, o.get());
  SetAction(sub, [o, sub] {
    for (const SizeFlag& f : kSizeFlags)
      if (sub->count(f.flag) > 0) o->given.insert(f.flag);
    return Run(*o);
  });
}

}  // namespace anyact::tools
