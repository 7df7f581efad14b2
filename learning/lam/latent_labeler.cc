#include "learning/lam/latent_labeler.h"

#include <algorithm>
#include <climits>
#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "core/error.h"

namespace anyact::learning::lam {

FramePairParams ReadPairParams(const std::string& lam_dir) {
  const std::filesystem::path file = std::filesystem::path(lam_dir) / "train_config.yaml";
  FramePairParams p;
  if (!std::filesystem::exists(file)) return p;
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw core::ConfigError(file.string(), "(file)", "", e.what());
  }
  for (auto [key, field] : {std::pair{"window_s", &p.window_s}, {"nav_rate_hz", &p.discrete_rate_hz}}) {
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

LatentLabeler::LatentLabeler(const std::string& lam_dir)
    : LatentLabeler(LoadLam(lam_dir + "/lam.pt"), LoadBackbone(lam_dir + "/backbone.pt"), {},
                    ReadPairParams(lam_dir), lam_dir) {
  if (model_->options().UsesLanguage()) words_ = WordTokenizer::Load(lam_dir + "/vocab.txt");
}

LatentLabeler::LatentLabeler(LatentActionModel model, std::unique_ptr<Backbone> backbone,
                             WordTokenizer words, FramePairParams params, std::string name)
    : model_(std::move(model)),
      backbone_(std::move(backbone)),
      words_(std::move(words)),
      params_(params),
      name_(std::move(name)) {
  params_.Validate();
  model_->eval();
}

std::string LatentLabeler::codebook() const {
  const LamOptions& o = model_->options();
  if (o.stage == 2) return "task-centric";
  return o.language ? "task-irrelevant" : "genie";
}

LatentLabels LatentLabeler::Label(const Demo& demo, int64_t batch) {
  const std::string source = "demo '" + demo.instruction + "' (" + demo.embodiment + ")";
  if (demo.num_steps <= 0 || demo.height <= 0 || demo.width <= 0)
    throw core::ConfigError(source, "frames", std::to_string(demo.num_steps), "none to label");
  const FrameClock clock = ClockForEmbodiment(demo.embodiment, demo.control_rate_hz);
  int k = 0;
  try {
    k = FrameInterval(clock, INT_MAX, params_);  // the embodiment's k, not clamped to this demo
  } catch (const core::ConfigError& e) {
    throw core::ConfigError(source, "control_rate_hz", std::to_string(demo.control_rate_hz),
                            e.what());
  }
  torch::NoGradGuard no_grad;
  const int64_t steps = demo.num_steps;
  std::vector<torch::Tensor> parts;
  for (int64_t s = 0; s < steps; s += batch) {
    const int64_t n = std::min(batch, steps - s);
    const uint8_t* first = demo.frames.data() + s * demo.height * demo.width * 3;
    parts.push_back(backbone_->Encode(
        FramesToTensor(first, n, demo.height, demo.width, backbone_->image_size())));
  }
  const torch::Tensor features = torch::cat(parts);
  // (o_t, o_min(t+k, T-1)) for every t: the last steps see the episode's end as their future.
  const torch::Tensor later = torch::clamp(torch::arange(steps) + k, 0, steps - 1);
  torch::Tensor words;
  if (model_->options().UsesLanguage()) {
    const auto ids = words_.Encode(demo.instruction, static_cast<int>(model_->options().max_words));
    words = torch::tensor(ids, torch::kInt64).unsqueeze(0);
  }
  std::vector<torch::Tensor> codes;
  for (int64_t s = 0; s < steps; s += batch) {
    const int64_t e = std::min(steps, s + batch);
    const torch::Tensor b_words = words.defined() ? words.expand({e - s, -1}) : words;
    const LamOutput out =
        model_->forward(features.slice(0, s, e), features.index_select(0, later.slice(0, s, e)),
                        b_words);
    codes.push_back(out.tc ? out.tc->indices : out.ti.indices);
  }
  const torch::Tensor tokens = torch::cat(codes).to(torch::kInt32).contiguous();
  LatentLabels l;
  l.num_tokens = static_cast<int>(tokens.size(1));
  l.num_codes = static_cast<int>(model_->options().num_codes);
  l.k = k;
  l.model = name_ + " (" + codebook() + ")";
  l.tokens.assign(tokens.data_ptr<int32_t>(), tokens.data_ptr<int32_t>() + tokens.numel());
  l.history.assign(l.tokens.size(), -1);
  const size_t shift = static_cast<size_t>(k) * static_cast<size_t>(l.num_tokens);
  if (shift < l.tokens.size())
    std::copy(l.tokens.begin(), l.tokens.end() - static_cast<std::ptrdiff_t>(shift),
              l.history.begin() + static_cast<std::ptrdiff_t>(shift));
  return l;
}

}  // namespace anyact::learning::lam
