#include "learning/lam/lam_folder.h"

#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "core/error.h"
#include "core/progress.h"
#include "learning/lam/torch_threads.h"

namespace anyact::learning::lam {

namespace {

// train_config.yaml of a folder; a null node when there is none.
YAML::Node LoadTrainConfig(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) return YAML::Node();
  try {
    return YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw core::ConfigError(file.string(), "(file)", "", e.what());
  }
}

}  // namespace

FramePairParams ReadPairParams(const std::string& dir) {
  const std::filesystem::path file = std::filesystem::path(dir) / "train_config.yaml";
  FramePairParams p;
  const YAML::Node root = LoadTrainConfig(file);
  if (!root) return p;
  for (auto [key, field] :
       {std::pair{"window_s", &p.window_s}, {"nav_rate_hz", &p.discrete_rate_hz}}) {
    if (!root[key]) continue;
    try {
      *field = root[key].as<double>();
    } catch (const YAML::Exception&) {
      throw core::ConfigError(file.string(), key, root[key].Scalar(), "is not a number");
    }
  }
  try {
    p.Validate();
  } catch (const core::ConfigError& e) {
    throw core::ConfigError(file.string(), "window_s/nav_rate_hz", "", e.what());
  }
  return p;
}

std::string ReadInitFolder(const std::string& dir) {
  const std::filesystem::path file = std::filesystem::path(dir) / "train_config.yaml";
  const YAML::Node root = LoadTrainConfig(file);
  if (!root || !root["init"]) return "";
  if (!root["init"].IsScalar())
    throw core::ConfigError(file.string(), "init", "", "is not a folder name");
  return root["init"].Scalar();
}

std::string LamFolder::codebook() const {
  const LamOptions& o = model->options();
  if (o.stage == 2) return "task-centric";
  return o.language ? "task-irrelevant" : "genie";
}

LamFolder LoadLamFolder(const std::string& dir) {
  LamFolder f;
  f.dir = dir;
  f.model = LoadLam(dir + "/lam.pt");
  f.model->eval();
  f.backbone = LoadBackbone(dir + "/backbone.pt");
  if (f.model->options().ReadsWords()) f.words = WordTokenizer::Load(dir + "/vocab.txt");
  f.pairs = ReadPairParams(dir);
  return f;
}

LabelledPairs LabelDatasets(LamFolder& lam, const std::vector<std::string>& files, int stride,
                            bool keep_frames, int threads) {
  UseThreadsFor(ComputePhase::kConvolution, threads);
  FramePairParams pp = lam.pairs;
  pp.stride = stride;
  LabelledPairs out{PairDataset::Load(files, pp, lam.backbone->image_size()), {}};
  {
    core::Progress progress("backbone features", out.data.num_frames());
    out.data.ComputeFeatures(*lam.backbone, 64, keep_frames,
                             [&](int64_t d, int64_t) { progress.Update(d); });
  }
  UseThreadsFor(ComputePhase::kTransformer, threads);
  out.labels = LabelPairs(lam.model, out.data, lam.tokenizer());
  return out;
}

}  // namespace anyact::learning::lam
