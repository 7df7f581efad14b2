#include "learning/lam/patch_backbone.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "core/error.h"

namespace anyact::learning::lam {
namespace {

namespace F = torch::nn::functional;

constexpr char kOptionsKey[] = "anyact_patch_encoder_options";

int64_t Downsamplings(const PatchBackboneOptions& o) {
  return std::countr_zero(static_cast<uint64_t>(o.image_size / o.grid));
}

torch::Tensor Resize(const torch::Tensor& frames, int64_t size) {
  if (frames.size(2) == size && frames.size(3) == size) return frames;
  return F::interpolate(frames, F::InterpolateFuncOptions()
                                    .size(std::vector<int64_t>{size, size})
                                    .mode(torch::kBilinear)
                                    .align_corners(false));
}

// B x P x D from a 3-D token output or a 4-D feature map.
torch::Tensor ToPatchTokens(const torch::Tensor& out, const std::string& source) {
  if (out.dim() == 3) return out;
  if (out.dim() == 4) return out.flatten(2).transpose(1, 2);
  throw core::ConfigError(source, "output shape", c10::str(out.sizes()),
                          "a backbone must return B x P x D or B x D x h x w");
}

class ConvBackbone : public Backbone {
 public:
  explicit ConvBackbone(PatchEncoder encoder) : encoder_(std::move(encoder)) { encoder_->Freeze(); }
  torch::Tensor Encode(const torch::Tensor& frames) override {
    torch::NoGradGuard no_grad;
    return encoder_->forward(Resize(frames, image_size()));
  }
  int64_t num_patches() const override { return encoder_->options().num_patches(); }
  int64_t feature_dim() const override { return encoder_->options().feature_dim; }
  int64_t image_size() const override { return encoder_->options().image_size; }
  std::string name() const override { return "conv"; }

 private:
  PatchEncoder encoder_;
};

class TorchScriptBackbone : public Backbone {
 public:
  TorchScriptBackbone(torch::jit::Module module, std::string path, int64_t size, bool normalize)
      : module_(std::move(module)), path_(std::move(path)), size_(size), normalize_(normalize) {
    module_.eval();
    const torch::Tensor probe = Encode(torch::full({1, 3, size_, size_}, 0.5));
    patches_ = probe.size(1);
    dim_ = probe.size(2);
  }
  torch::Tensor Encode(const torch::Tensor& frames) override {
    torch::NoGradGuard no_grad;
    torch::Tensor x = Resize(frames, size_);
    if (normalize_) {
      // ImageNet statistics, which DINOv2 and most exported vision backbones expect.
      const auto mean = torch::tensor({0.485f, 0.456f, 0.406f}).view({1, 3, 1, 1});
      const auto std = torch::tensor({0.229f, 0.224f, 0.225f}).view({1, 3, 1, 1});
      x = (x - mean) / std;
    }
    c10::IValue out = module_.forward({x});
    if (out.isTuple()) out = out.toTupleRef().elements().at(0);
    if (!out.isTensor()) {
      throw core::ConfigError(path_, "output type", out.tagKind(),
                              "a backbone's forward must return a tensor");
    }
    return ToPatchTokens(out.toTensor(), path_).contiguous();
  }
  int64_t num_patches() const override { return patches_; }
  int64_t feature_dim() const override { return dim_; }
  int64_t image_size() const override { return size_; }
  std::string name() const override { return "torchscript:" + path_; }

 private:
  torch::jit::Module module_;
  std::string path_;
  int64_t size_, patches_ = 0, dim_ = 0;
  bool normalize_;
};

}  // namespace

void PatchBackboneOptions::Validate() const {
  auto bad = [](const char* key, auto value, const char* why) {
    throw core::ConfigError("patch backbone", key, std::to_string(value), why);
  };
  if (grid < 1) bad("grid", grid, "must be >= 1");
  if (image_size < grid || image_size % grid != 0)
    bad("image_size", image_size, "must be a multiple of grid");
  const int64_t patch = image_size / grid;
  if (patch < 2 || (patch & (patch - 1)) != 0)
    bad("image_size", image_size, "image_size / grid must be a power of two >= 2");
  if (feature_dim < 1) bad("feature_dim", feature_dim, "must be >= 1");
  if (width < 1) bad("width", width, "must be >= 1");
  if (!(mask_ratio >= 0 && mask_ratio < 1)) bad("mask_ratio", mask_ratio, "must be in [0, 1)");
}

PatchEncoderImpl::PatchEncoderImpl(const PatchBackboneOptions& options) : options_(options) {
  options_.Validate();
  convs_ = torch::nn::Sequential();
  int64_t channels = 3;
  for (int64_t i = 0; i < Downsamplings(options_); ++i) {
    const int64_t out = i == 0 ? options_.width : 2 * options_.width;
    convs_->push_back(
        torch::nn::Conv2d(torch::nn::Conv2dOptions(channels, out, 3).stride(2).padding(1)));
    convs_->push_back(torch::nn::GELU());
    channels = out;
  }
  // One conv at patch resolution mixes neighbouring patches before the projection.
  convs_->push_back(torch::nn::Conv2d(torch::nn::Conv2dOptions(channels, channels, 3).padding(1)));
  convs_->push_back(torch::nn::GELU());
  convs_->push_back(torch::nn::Conv2d(torch::nn::Conv2dOptions(channels, options_.feature_dim, 1)));
  register_module("convs", convs_);
  norm_ = register_module(
      "norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({options_.feature_dim})));
}

torch::Tensor PatchEncoderImpl::forward(const torch::Tensor& frames) {
  TORCH_CHECK(frames.dim() == 4 && frames.size(1) == 3 && frames.size(2) == options_.image_size &&
                  frames.size(3) == options_.image_size,
              "patch encoder: frames ", frames.sizes(), " are not B x 3 x ", options_.image_size,
              " x ", options_.image_size);
  return norm_(convs_->forward(frames).flatten(2).transpose(1, 2));
}

void PatchEncoderImpl::Freeze() {
  for (auto& p : parameters()) p.set_requires_grad(false);
  eval();
}

PatchAutoencoderImpl::PatchAutoencoderImpl(const PatchBackboneOptions& options)
    : options_(options) {
  encoder_ = register_module("encoder", PatchEncoder(options_));
  decoder_ = torch::nn::Sequential();
  // Channels halve as the resolution doubles: at full width the 64-128 px layers had ten times
  // the encoder's multiply-adds, and a thin decoder leaves more of the work to the features.
  int64_t channels = 2 * options_.width;
  decoder_->push_back(
      torch::nn::Conv2d(torch::nn::Conv2dOptions(options_.feature_dim, channels, 1)));
  decoder_->push_back(torch::nn::GELU());
  const int64_t n = Downsamplings(options_);
  for (int64_t i = 0; i < n; ++i) {
    const int64_t out = i + 1 == n ? 3 : std::max<int64_t>(channels / 2, 8);
    decoder_->push_back(torch::nn::ConvTranspose2d(
        torch::nn::ConvTranspose2dOptions(channels, out, 4).stride(2).padding(1)));
    if (i + 1 < n) decoder_->push_back(torch::nn::GELU());
    channels = out;
  }
  decoder_->push_back(torch::nn::Sigmoid());
  register_module("decoder", decoder_);
}

torch::Tensor PatchAutoencoderImpl::Reconstruct(const torch::Tensor& frames) {
  const int64_t g = options_.grid;
  const torch::Tensor tokens = encoder_->forward(frames);  // B x P x D
  return decoder_->forward(tokens.transpose(1, 2).reshape({frames.size(0), -1, g, g}));
}

torch::Tensor PatchAutoencoderImpl::PretrainLoss(const torch::Tensor& frames) {
  torch::Tensor input = frames;
  if (options_.mask_ratio > 0) {
    const int64_t g = options_.grid;
    // Hidden patches become mid-grey: the encoder must infer them from their context.
    const torch::Tensor hide =
        (torch::rand({frames.size(0), 1, g, g}) < options_.mask_ratio).to(frames.dtype());
    const torch::Tensor mask =
        F::interpolate(hide, F::InterpolateFuncOptions()
                                 .size(std::vector<int64_t>{frames.size(2), frames.size(3)})
                                 .mode(torch::kNearest));
    input = frames * (1 - mask) + 0.5 * mask;
  }
  return torch::mse_loss(Reconstruct(input), frames);
}

torch::Tensor FramesToTensor(const uint8_t* data, int64_t count, int64_t height, int64_t width,
                             int64_t size) {
  const torch::Tensor raw =
      torch::from_blob(const_cast<uint8_t*>(data), {count, height, width, 3}, torch::kUInt8);
  return Resize(raw.permute({0, 3, 1, 2}).to(torch::kFloat32).div(255.0), size).contiguous();
}

void SavePatchEncoder(const PatchEncoder& encoder, const std::string& path) {
  torch::serialize::OutputArchive archive;
  encoder->save(archive);
  const PatchBackboneOptions& o = encoder->options();
  archive.write(kOptionsKey,
                torch::tensor({o.image_size, o.grid, o.feature_dim, o.width}, torch::kInt64));
  archive.save_to(path);
}

namespace {
bool ReadOptions(torch::serialize::InputArchive& archive, PatchBackboneOptions* o) {
  torch::Tensor t;
  if (!archive.try_read(kOptionsKey, t) || t.numel() != 4) return false;
  o->image_size = t[0].item<int64_t>();
  o->grid = t[1].item<int64_t>();
  o->feature_dim = t[2].item<int64_t>();
  o->width = t[3].item<int64_t>();
  return true;
}
}  // namespace

PatchEncoder LoadPatchEncoder(const std::string& path) {
  torch::serialize::InputArchive archive;
  PatchBackboneOptions o;
  try {
    archive.load_from(path);
  } catch (const c10::Error& e) {
    throw core::RuntimeError(path + ": cannot read a patch encoder: " + e.what_without_backtrace());
  }
  if (!ReadOptions(archive, &o))
    throw core::RuntimeError(path + ": not a patch encoder saved by anyact (no options)");
  PatchEncoder encoder(o);
  encoder->load(archive);
  return encoder;
}

std::unique_ptr<Backbone> MakeBackbone(PatchEncoder encoder) {
  return std::make_unique<ConvBackbone>(std::move(encoder));
}

std::unique_ptr<Backbone> LoadTorchScriptBackbone(const std::string& path, int64_t image_size,
                                                  bool normalize) {
  torch::jit::Module module;
  try {
    module = torch::jit::load(path);
  } catch (const c10::Error& e) {
    throw core::RuntimeError(path + ": cannot load TorchScript: " + e.what_without_backtrace());
  }
  if (!module.find_method("forward"))
    throw core::RuntimeError(path + ": the TorchScript module has no forward method");
  return std::make_unique<TorchScriptBackbone>(std::move(module), path, image_size, normalize);
}

std::unique_ptr<Backbone> LoadBackbone(const std::string& path) {
  {
    torch::serialize::InputArchive archive;
    PatchBackboneOptions o;
    bool ours = false;
    try {
      archive.load_from(path);
      ours = ReadOptions(archive, &o);
    } catch (const c10::Error&) {
    }
    if (ours) return MakeBackbone(LoadPatchEncoder(path));
  }
  return LoadTorchScriptBackbone(path);
}

torch::Tensor PatchifyPixels(const torch::Tensor& frames, int64_t grid) {
  TORCH_CHECK(frames.dim() == 4 && frames.size(1) == 3 && frames.size(2) == frames.size(3) &&
                  grid > 0 && frames.size(2) % grid == 0,
              "patchify: frames ", frames.sizes(), " are not B x 3 x S x S with S a multiple of ",
              grid);
  const int64_t b = frames.size(0), ps = frames.size(2) / grid;
  return frames.reshape({b, 3, grid, ps, grid, ps})
      .permute({0, 2, 4, 1, 3, 5})
      .reshape({b, grid * grid, 3 * ps * ps});
}

}  // namespace anyact::learning::lam
