#include "policy_server/model_host.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "learning/lam/patch_backbone.h"
#include "learning/lam/torch_threads.h"
#include "learning/lam/word_tokenizer.h"
#include "learning/policy/latent_policy.h"
#include "learning/policy/model_folder.h"

namespace anyact::policy_server {
namespace {

namespace lam = learning::lam;
namespace pol = learning::policy;

// FNV-1a over the ids that name a request: its draws depend on nothing else.
uint64_t RequestSeed(uint64_t seed, const msg::Observation& o) {
  uint64_t h = 1469598103934665603ull;
  for (uint64_t v : {seed, uint64_t{o.embodiment_id}, o.episode_id, uint64_t{o.step}}) {
    for (int i = 0; i < 8; ++i) h = (h ^ ((v >> (8 * i)) & 0xff)) * 1099511628211ull;
  }
  return h;
}

// The observation's frame as H x W x 3 bytes; false with the reason when it is not one.
bool FrameOf(const msg::Observation& o, cv::Mat* rgb, std::string* why) {
  if (o.image_channels != 3) {
    *why = "image_channels=" + std::to_string(o.image_channels) + ", the policy reads RGB";
    return false;
  }
  if (o.image_encoding == msg::ImageEncoding::kRaw) {
    if (o.image.size() != size_t{o.image_width} * o.image_height * 3u) {
      *why = "raw image of " + std::to_string(o.image.size()) + " bytes for " +
             std::to_string(o.image_width) + "x" + std::to_string(o.image_height) + "x3";
      return false;
    }
    *rgb = cv::Mat(o.image_height, o.image_width, CV_8UC3, const_cast<uint8_t*>(o.image.data()));
    return true;
  }
  const cv::Mat bgr = cv::imdecode(o.image, cv::IMREAD_COLOR);
  if (bgr.empty() || bgr.cols != o.image_width || bgr.rows != o.image_height) {
    *why = "encoded image does not decode to " + std::to_string(o.image_width) + "x" +
           std::to_string(o.image_height);
    return false;
  }
  cv::cvtColor(bgr, *rgb, cv::COLOR_BGR2RGB);
  return true;
}

std::vector<float> ToVector(const torch::Tensor& t) {
  const torch::Tensor c = t.contiguous().to(torch::kFloat);
  return std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
}

class TorchHost final : public ModelHost {
 public:
  TorchHost(const std::string& dir, const HostOptions& options)
      : options_(options), manifest_(pol::ReadManifest(dir)) {
    lam::UseThreadsFor(lam::ComputePhase::kTransformer, options.threads);
    backbone_ = lam::LoadBackbone(manifest_.Path(manifest_.backbone));
    words_ = lam::WordTokenizer::Load(manifest_.Path(manifest_.words));
    policy_ = pol::LoadPolicy(manifest_.Path(manifest_.policy));
    const auto& po = policy_->options();
    const std::string file = dir + "/" + manifest_.policy;
    if (po.num_tokens != msg::kNumLatentTokens)
      throw core::ConfigError(file, "num_tokens", std::to_string(po.num_tokens),
                              "the wire carries " + std::to_string(msg::kNumLatentTokens));
    if (po.num_codes != msg::kNumCodes)
      throw core::ConfigError(file, "num_codes", std::to_string(po.num_codes),
                              "the wire's tokens are 0.." + std::to_string(msg::kNumCodes - 1));
    if (po.num_patches != backbone_->num_patches() || po.feature_dim != backbone_->feature_dim())
      throw core::ConfigError(file, "feature_dim", std::to_string(po.feature_dim),
                              "does not match the backbone's features");
    if (po.vocab_size != words_.size())
      throw core::ConfigError(file, "vocab_size", std::to_string(po.vocab_size),
                              "does not match " + manifest_.words);
    const size_t bytes = size_t(po.num_patches) * po.dim * 2;  // fp16 on the wire
    if (bytes > msg::kMaxEmbeddingBytes)
      throw core::ConfigError(file, "dim", std::to_string(po.dim),
                              "visual embeddings exceed the wire's bound");
  }

  std::vector<HostReply> Run(const std::vector<const msg::Observation*>& batch) override {
    torch::NoGradGuard no_grad;
    std::vector<HostReply> replies(batch.size());
    std::vector<size_t> rows;
    std::vector<torch::Tensor> frames, words, history;
    std::vector<torch::Generator> gens;
    const int64_t size = backbone_->image_size();
    const auto& po = policy_->options();
    for (size_t i = 0; i < batch.size(); ++i) {
      const msg::Observation& o = *batch[i];
      cv::Mat rgb;
      if (!FrameOf(o, &rgb, &replies[i].error)) continue;
      const cv::Mat contiguous = rgb.isContinuous() ? rgb : rgb.clone();
      frames.push_back(
          lam::FramesToTensor(contiguous.data, 1, contiguous.rows, contiguous.cols, size));
      words.push_back(torch::tensor(words_.Encode(o.instruction, int(po.max_words))).unsqueeze(0));
      std::vector<int64_t> h(msg::kNumLatentTokens, pol::kNoHistory);
      if (o.has_history)
        for (int j = 0; j < msg::kNumLatentTokens; ++j) h[j] = o.history_tokens[j];
      history.push_back(torch::tensor(h).unsqueeze(0));
      gens.push_back(at::detail::createCPUGenerator(RequestSeed(options_.seed, o)));
      rows.push_back(i);
    }
    if (rows.empty()) return replies;
    const torch::Tensor features = backbone_->Encode(torch::cat(frames));
    const pol::PolicyOutput out =
        policy_->Generate(features, torch::cat(words), torch::cat(history),
                          {options_.temperature, options_.top_p}, &gens);
    for (size_t r = 0; r < rows.size(); ++r) {
      HostReply& reply = replies[rows[r]];
      reply.ok = true;
      for (int j = 0; j < msg::kNumLatentTokens; ++j)
        reply.tokens[j] = static_cast<uint8_t>(out.tokens[r][j].item<int64_t>());
      reply.action_embeddings = ToVector(out.action_embeddings[r]);
      reply.visual_embeddings = ToVector(out.visual_embeddings[r]);
    }
    return replies;
  }

  int embed_dim() const override { return int(policy_->options().dim); }
  int num_visual() const override { return int(policy_->options().num_patches); }
  const std::string& version() const override { return manifest_.version; }

 private:
  HostOptions options_;
  pol::ModelManifest manifest_;
  std::unique_ptr<lam::Backbone> backbone_;
  lam::WordTokenizer words_;
  pol::LatentPolicy policy_{nullptr};
};

}  // namespace

std::unique_ptr<ModelHost> ModelHost::Load(const std::string& dir, const HostOptions& options) {
  return std::make_unique<TorchHost>(dir, options);
}

}  // namespace anyact::policy_server
