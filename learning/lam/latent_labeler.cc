#include "learning/lam/latent_labeler.h"

#include <algorithm>
#include <climits>
#include <filesystem>

#include "core/error.h"

namespace anyact::learning::lam {

LatentLabeler::LatentLabeler(LamFolder lam) : lam_(std::move(lam)) {
  lam_.model->eval();
  const std::string backbone = lam_.dir + "/backbone.pt";
  if (std::filesystem::exists(backbone)) backbone_id_ = BackboneId(backbone);
}

bool LatentLabeler::UsesCache(const Demo& demo) const {
  return !backbone_id_.empty() && demo.features.num_patches > 0 &&
         demo.features.backbone == backbone_id_ &&
         demo.features.half.size() ==
             size_t(demo.num_steps) * size_t(demo.features.num_patches) * size_t(demo.features.dim);
}

LatentLabels LatentLabeler::Label(const Demo& demo, int64_t batch) {
  const std::string source = "demo '" + demo.instruction + "' (" + demo.embodiment + ")";
  const bool cached = UsesCache(demo);
  if (demo.num_steps <= 0 || (!cached && (demo.height <= 0 || demo.width <= 0)))
    throw core::ConfigError(source, "frames", std::to_string(demo.num_steps), "none to label");
  const FrameClock clock = ClockForEmbodiment(demo.embodiment, demo.control_rate_hz);
  int k = 0;
  try {
    k = FrameInterval(clock, INT_MAX, lam_.pairs);  // the embodiment's k, not clamped to this demo
  } catch (const core::ConfigError& e) {
    throw core::ConfigError(source, "control_rate_hz", std::to_string(demo.control_rate_hz),
                            e.what());
  }
  torch::NoGradGuard no_grad;
  const int64_t steps = demo.num_steps;
  torch::Tensor features;
  if (cached) {
    const PatchFeatures& f = demo.features;
    features = torch::from_blob(const_cast<uint16_t*>(f.half.data()), {steps, f.num_patches, f.dim},
                                torch::kHalf)
                   .to(torch::kFloat);
  } else {
    std::vector<torch::Tensor> parts;
    for (int64_t s = 0; s < steps; s += batch) {
      const int64_t n = std::min(batch, steps - s);
      const uint8_t* first = demo.frames.data() + s * demo.height * demo.width * 3;
      parts.push_back(lam_.backbone->Encode(
          FramesToTensor(first, n, demo.height, demo.width, lam_.backbone->image_size())));
    }
    // Rounded as the cache keeps them, so both paths label alike.
    features = torch::cat(parts).to(torch::kHalf).to(torch::kFloat);
  }
  // (o_t, o_min(t+k, T-1)) for every t: the last steps see the episode's end as their future.
  const torch::Tensor later = torch::clamp(torch::arange(steps) + k, 0, steps - 1);
  torch::Tensor words;
  if (lam_.model->options().ReadsWords()) {
    const auto ids =
        lam_.words.Encode(demo.instruction, static_cast<int>(lam_.model->options().max_words));
    words = torch::tensor(ids, torch::kInt64).unsqueeze(0);
  }
  std::vector<torch::Tensor> codes;
  for (int64_t s = 0; s < steps; s += batch) {
    const int64_t e = std::min(steps, s + batch);
    const torch::Tensor b_words = words.defined() ? words.expand({e - s, -1}) : words;
    const LamOutput out = lam_.model->forward(
        features.slice(0, s, e), features.index_select(0, later.slice(0, s, e)), b_words);
    codes.push_back(out.tc ? out.tc->indices : out.ti.indices);
  }
  const torch::Tensor tokens = torch::cat(codes).to(torch::kInt32).contiguous();
  LatentLabels l;
  l.num_tokens = static_cast<int>(tokens.size(1));
  l.num_codes = static_cast<int>(lam_.model->options().LabelCodes());
  l.k = k;
  l.model = lam_.dir + " (" + lam_.codebook() + ")";
  l.tokens.assign(tokens.data_ptr<int32_t>(), tokens.data_ptr<int32_t>() + tokens.numel());
  l.history.assign(l.tokens.size(), -1);
  const size_t shift = static_cast<size_t>(k) * static_cast<size_t>(l.num_tokens);
  if (shift < l.tokens.size())
    std::copy(l.tokens.begin(), l.tokens.end() - static_cast<std::ptrdiff_t>(shift),
              l.history.begin() + static_cast<std::ptrdiff_t>(shift));
  return l;
}

}  // namespace anyact::learning::lam
