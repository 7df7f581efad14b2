#include "learning/decoders/torch_decoder.h"

#include <algorithm>

#include "core/error.h"
#include "learning/decoders/latent_decoder.h"
#include "learning/policy/model_folder.h"

namespace anyact::learning::decoders {
namespace {

namespace sdk = embodiments::sdk;

void Expect(int64_t got, int64_t want, const std::string& file, const char* key) {
  if (got != want)
    throw core::ConfigError(file, key, std::to_string(got),
                            "the embodiment's spec.yaml says " + std::to_string(want));
}

class TorchDecoder final : public sdk::Decoder {
 public:
  TorchDecoder(LatentDecoder net, const sdk::EmbodimentSpec& spec, std::string version)
      : net_(std::move(net)), spec_(spec), version_(std::move(version)) {}

  sdk::ActionChunk Decode(const sdk::LatentReply& reply) override {
    torch::NoGradGuard no_grad;
    const auto& o = net_->options();
    if (reply.embed_dim != o.embed_dim ||
        reply.action_embeddings.size() != size_t(sdk::kNumLatentTokens) * o.embed_dim ||
        reply.visual_embeddings.size() != size_t(reply.num_visual) * o.embed_dim)
      throw core::ConfigError(
          "decoder " + spec_.name, "embed_dim", std::to_string(reply.embed_dim),
          "the reply does not fit a decoder of d=" + std::to_string(o.embed_dim));
    const torch::Tensor visual =
        torch::from_blob(const_cast<float*>(reply.visual_embeddings.data()),
                         {1, reply.num_visual, o.embed_dim}, torch::kFloat);
    const torch::Tensor actions =
        torch::from_blob(const_cast<float*>(reply.action_embeddings.data()),
                         {1, sdk::kNumLatentTokens, o.embed_dim}, torch::kFloat);
    torch::Tensor proprio;
    if (o.proprio_dim > 0) {
      if (reply.proprio.size() != size_t(o.proprio_dim))
        throw core::ConfigError("decoder " + spec_.name, "proprio",
                                std::to_string(reply.proprio.size()) + " values",
                                "the decoder reads " + std::to_string(o.proprio_dim));
      proprio = torch::from_blob(const_cast<float*>(reply.proprio.data()), {1, o.proprio_dim},
                                 torch::kFloat);
    }
    const torch::Tensor y = net_->forward(visual, actions, proprio)[0];
    sdk::ActionChunk chunk;
    chunk.chunk_size = int(o.chunk_size);
    chunk.action_dim = spec_.action_dim();
    if (o.discrete()) {
      const torch::Tensor ids = y.argmax(-1).to(torch::kFloat);
      chunk.values.assign(ids.data_ptr<float>(), ids.data_ptr<float>() + ids.numel());
      return chunk;
    }
    const torch::Tensor c = y.contiguous();
    chunk.values.assign(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
    // [-1, 1] onto the range the decoder was trained on, then into the spec's limits.
    const float* low = net_->action_low().data_ptr<float>();
    const float* high = net_->action_high().data_ptr<float>();
    for (size_t i = 0; i < chunk.values.size(); ++i) {
      const size_t a = i % spec_.actions.size();
      const double v = low[a] + (chunk.values[i] + 1.0) * 0.5 * (high[a] - low[a]);
      chunk.values[i] = float(std::clamp(v, spec_.actions[a].low, spec_.actions[a].high));
    }
    return chunk;
  }
  std::string version() const override { return version_; }

 private:
  LatentDecoder net_;
  sdk::EmbodimentSpec spec_;
  std::string version_;
};

}  // namespace

std::unique_ptr<sdk::Decoder> LoadTorchDecoder(const std::string& models_dir,
                                               const sdk::EmbodimentSpec& spec) {
  const policy::ModelManifest m = policy::ReadManifest(models_dir);
  const std::string file = m.DecoderPath(spec.name);
  LatentDecoder net = LoadDecoder(file);
  const auto& o = net->options();
  Expect(o.chunk_size, spec.chunk_size, file, "chunk_size");
  if (spec.discrete()) {
    Expect(o.num_classes, int64_t(spec.discrete_actions.size()), file, "num_classes");
  } else {
    Expect(o.action_dim, spec.action_dim(), file, "action_dim");
    Expect(o.num_classes, 0, file, "num_classes");
  }
  if (o.proprio_dim > 0) {
    Expect(o.proprio_dim, spec.proprio_dim, file, "proprio_dim");
    Expect(o.axis_angle_at, spec.proprio_axis_angle_at, file, "axis_angle_at");
  }
  return std::make_unique<TorchDecoder>(std::move(net), spec, m.version + "/" + spec.name);
}

}  // namespace anyact::learning::decoders
