#include "tools/train_lam_options.h"

#include <fstream>
#include <utility>

#include "core/error.h"
#include "learning/lam/lr_schedule.h"

namespace anyact::tools {

namespace fs = std::filesystem;
using learning::lam::LrSchedule;

void AddTrainLamOptions(CLI::App* sub, TrainLamOptions* o) {
  sub->add_option("--stage", o->stage, "1: language-conditioned; 2: task-centric")
      ->required()
      ->check(CLI::IsMember({1, 2}));
  sub->add_option("--variant", o->variant, "univla or genie (one stage, no language)")
      ->capture_default_str();
  sub->add_option("--target", o->target, "features (the paper) or pixels (the ablation)")
      ->capture_default_str();
  sub->add_option("--ti-encoder", o->ti_encoder,
                  "stage 2: frozen (default: the TI tokens stay the stage-1 model's) or shared "
                  "(one encoder retrained for both codebooks, as the paper's code)");
  sub->add_option("--tc-init", o->tc_init,
                  "stage 2 with the frozen TI encoder: the TC encoder and decoder start from "
                  "stage1's weights or fresh")
      ->capture_default_str();
  sub->add_option("--data", o->data, "HDF5 datasets (frames and instructions)")->required();
  sub->add_option("--out", o->out, "output folder")->required();
  sub->add_option("--init", o->init, "stage 2: the stage-1 output folder");
  sub->add_option("--backbone", o->backbone, "patch backbone file (ours or TorchScript)");
  sub->add_option("--steps", o->steps, "training steps")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000000));
  sub->add_option("--batch", o->batch, "frame pairs per step")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  sub->add_option("--lr", o->lr, "AdamW learning rate")
      ->capture_default_str()
      ->check(CLI::Range(1e-12, 10.0));
  sub->add_option("--warmup", o->warmup, "linear warm-up steps")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000000));
  sub->add_option("--lr-schedule", o->lr_schedule,
                  "after the warm-up: constant, or cosine down to a tenth of --lr at --steps")
      ->check(CLI::IsMember(std::vector<std::string>(std::begin(LrSchedule::kKindNames),
                                                     std::end(LrSchedule::kKindNames))))
      ->capture_default_str();
  sub->add_option("--seed", o->seed, "torch seed")->capture_default_str();
  sub->add_option("--backbone-steps", o->backbone_steps, "backbone pretraining steps")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000000));
  sub->add_option("--window", o->window_s, "seconds between the frames of a pair")
      ->capture_default_str()
      ->check(CLI::Range(1e-3, 60.0));
  sub->add_option("--nav-rate", o->nav_rate_hz, "steps per second of the discrete navigation agent")
      ->capture_default_str()
      ->check(CLI::Range(1e-3, 1000.0));
  sub->add_option("--stride", o->stride, "frames between consecutive pairs")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  sub->add_option("--model-dim", o->model_dim, "transformer width")
      ->capture_default_str()
      ->check(CLI::Range(1, 65536));
  sub->add_option("--blocks", o->blocks, "encoder and decoder blocks")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  sub->add_option("--heads", o->heads, "attention heads")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  sub->add_option("--queries", o->queries, "action tokens per codebook")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  sub->add_option("--codes", o->codes, "codes per codebook")
      ->capture_default_str()
      ->check(CLI::Range(2, 65536));
  sub->add_option("--tc-queries", o->tc_queries,
                  "stage 2: task-centric tokens (default: as many as stage 1's)");
  sub->add_option("--tc-codes", o->tc_codes,
                  "stage 2: task-centric codes (default: as many as stage 1's)");
  sub->add_option("--dead-after", o->dead_after, "idle batches before a code restarts")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000000));
  sub->add_option("--log-every", o->log_every, "steps per CSV row")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000000));
  sub->add_option("--checkpoint-every", o->checkpoint_every, "steps per checkpoint")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000000));
  sub->add_flag("--resume", o->resume, "continue from --out's checkpoint");
  sub->add_flag("--force", o->force, "start over in an --out that holds an earlier run");
  sub->add_option("--threads", o->threads, "BLAS threads")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  sub->add_flag("!--no-probe", o->probe, "skip the probe table at the end (lam probe makes one)");
}

void Validate(const TrainLamOptions& o) {
  const std::string src = "train lam";
  if (o.stage != 1 && o.stage != 2)
    throw core::ConfigError(src, "--stage", std::to_string(o.stage), "must be 1 or 2");
  if (o.variant != "univla" && o.variant != "genie")
    throw core::ConfigError(src, "--variant", o.variant, "must be univla or genie");
  if (o.target != "features" && o.target != "pixels")
    throw core::ConfigError(src, "--target", o.target, "must be features or pixels");
  if (!o.ti_encoder.empty() && o.ti_encoder != "shared" && o.ti_encoder != "frozen")
    throw core::ConfigError(src, "--ti-encoder", o.ti_encoder, "must be frozen or shared");
  if (!o.ti_encoder.empty() && o.stage != 2)
    throw core::ConfigError(src, "--ti-encoder", o.ti_encoder, "is a stage-2 choice");
  if (o.tc_init != "stage1" && o.tc_init != "fresh")
    throw core::ConfigError(src, "--tc-init", o.tc_init, "must be stage1 or fresh");
  if (o.tc_init == "fresh" && (o.stage != 2 || o.ti_encoder == "shared"))
    throw core::ConfigError(src, "--tc-init", o.tc_init,
                            "is a stage-2 choice with --ti-encoder frozen");
  for (const auto& [key, v] :
       {std::pair{"--tc-queries", o.tc_queries}, {"--tc-codes", o.tc_codes}}) {
    if (v < 0) throw core::ConfigError(src, key, std::to_string(v), "must be >= 0");
    if (v > 0 && o.stage != 2)
      throw core::ConfigError(src, key, std::to_string(v), "is a stage-2 size");
  }
  if (o.variant == "genie" && o.stage == 2)
    throw core::ConfigError(src, "--variant", o.variant, "the Genie-style model has one stage");
  if (o.stage == 2 && !o.backbone.empty())
    throw core::ConfigError(src, "--backbone", o.backbone, "stage 2 uses the stage-1 backbone");
  if (o.stage == 2 && o.init.empty() && !o.resume)
    throw core::ConfigError(src, "--init", "", "stage 2 starts from a stage-1 --out folder");
  for (const auto& [key, v] : {std::pair{"--steps", o.steps},
                               {"--batch", o.batch},
                               {"--log-every", o.log_every},
                               {"--checkpoint-every", o.checkpoint_every}}) {
    if (v < 1) throw core::ConfigError(src, key, std::to_string(v), "must be >= 1");
  }
  if (!(o.lr > 0)) throw core::ConfigError(src, "--lr", std::to_string(o.lr), "must be > 0");
  if (o.threads < 1)
    throw core::ConfigError(src, "--threads", std::to_string(o.threads), "must be >= 1");
  for (const std::string& f : o.data)
    if (!fs::exists(f)) throw core::ConfigError(src, "--data", f, "no such file");
}

void WriteTrainConfig(const TrainLamOptions& o, const std::string& init, const fs::path& path) {
  std::ofstream out(path);
  out << "stage: " << o.stage << "\nvariant: " << o.variant << "\ntarget: " << o.target
      << "\nwindow_s: " << o.window_s << "\nnav_rate_hz: " << o.nav_rate_hz
      << "\nstride: " << o.stride << "\nsteps: " << o.steps << "\nbatch: " << o.batch
      << "\nlr: " << o.lr << "\nlr_schedule: " << o.lr_schedule << "\nwarmup: " << o.warmup
      << "\nseed: " << o.seed << "\nmodel_dim: " << o.model_dim << "\nblocks: " << o.blocks
      << "\nheads: " << o.heads << "\nqueries: " << o.queries << "\ncodes: " << o.codes;
  if (o.stage == 2) {
    out << "\ntc_queries: " << o.tc_queries << "\ntc_codes: " << o.tc_codes;
  }
  out << "\nti_encoder: "
      << (o.stage != 2           ? "none"
          : o.ti_encoder.empty() ? "frozen"
                                 : o.ti_encoder)
      << "\ntc_init: " << (o.stage == 2 ? o.tc_init : "none");
  if (!init.empty()) out << "\ninit: \"" << init << '"';
  out << "\ndata:\n";
  for (const std::string& f : o.data) out << "  - \"" << f << "\"\n";
  if (!out) throw core::RuntimeError(path.string() + ": cannot write");
}

}  // namespace anyact::tools
