#pragma once
// The frozen patch backbone of the LAM: RGB frame -> P patch tokens of D features (the role
// DINOv2 plays in the paper). Default: a small conv encoder pre-trained here by masked frame
// reconstruction, then frozen; alternative: a TorchScript export (e.g. of DINOv2).
//
//   PatchAutoencoder ae(PatchBackboneOptions{});       // 128 px -> 8 x 8 patches x 64
//   loss = ae->PretrainLoss(frames);                   // frames: B x 3 x 128 x 128 in [0, 1]
//   SavePatchEncoder(ae->encoder(), "backbone.pt");
//   std::unique_ptr<Backbone> b = LoadBackbone("backbone.pt");   // or a TorchScript file
//   torch::Tensor f = b->Encode(frames);               // B x 64 x 64, no gradient

#include <cstdint>
#include <memory>
#include <string>

#include <torch/script.h>
#include <torch/torch.h>

namespace anyact::learning::lam {

struct PatchBackboneOptions {
  int64_t image_size = 128;  // input frames are resized to this square size
  int64_t grid = 8;          // patches per side: P = grid^2
  int64_t feature_dim = 64;  // D
  int64_t width = 32;        // channels of the first conv; doubled once, then kept
  double mask_ratio = 0.5;   // share of input patches hidden in pretraining (masked reconstruction)
  void Validate() const;     // throws core::ConfigError naming the key and value
  int64_t num_patches() const { return grid * grid; }
};

// Strided convs down to grid x grid, a 1x1 projection to D and a LayerNorm per patch (so the
// LAM's regression targets have unit scale, as DINOv2's normalised patch tokens).
class PatchEncoderImpl : public torch::nn::Module {
 public:
  explicit PatchEncoderImpl(const PatchBackboneOptions& options);
  torch::Tensor forward(const torch::Tensor& frames);  // B x 3 x S x S -> B x P x D
  void Freeze();                                       // no gradients, eval mode
  const PatchBackboneOptions& options() const { return options_; }

 private:
  PatchBackboneOptions options_;
  torch::nn::Sequential convs_{nullptr};
  torch::nn::LayerNorm norm_{nullptr};
};
TORCH_MODULE(PatchEncoder);

// The encoder plus a transposed-conv decoder used only for pretraining: hide a random share of
// 1/grid-sized input patches and reconstruct the whole frame from the patch tokens.
class PatchAutoencoderImpl : public torch::nn::Module {
 public:
  explicit PatchAutoencoderImpl(const PatchBackboneOptions& options);
  torch::Tensor Reconstruct(const torch::Tensor& frames);  // B x 3 x S x S in [0, 1]
  // MSE of the reconstruction, from frames masked with torch's generator (seed it).
  torch::Tensor PretrainLoss(const torch::Tensor& frames);
  PatchEncoder encoder() const { return encoder_; }

 private:
  PatchBackboneOptions options_;
  PatchEncoder encoder_{nullptr};
  torch::nn::Sequential decoder_{nullptr};
};
TORCH_MODULE(PatchAutoencoder);

// A frozen feature extractor for LAM training and labelling.
class Backbone {
 public:
  virtual ~Backbone() = default;
  // frames: B x 3 x H x W float in [0, 1] (any H, W; resized) -> B x P x D, without gradient.
  virtual torch::Tensor Encode(const torch::Tensor& frames) = 0;
  virtual int64_t num_patches() const = 0;
  virtual int64_t feature_dim() const = 0;
  virtual int64_t image_size() const = 0;
  virtual std::string name() const = 0;
};

// Frames T x H x W x 3 uint8 (the dataset layout) -> T x 3 x size x size float in [0, 1].
torch::Tensor FramesToTensor(const uint8_t* data, int64_t count, int64_t height, int64_t width,
                             int64_t size);

// Frames B x 3 x S x S -> B x grid^2 x (3 * (S / grid)^2): the pixels of each patch, row-major
// patches (the pixel-target ablation's regression target). S must be a multiple of grid.
torch::Tensor PatchifyPixels(const torch::Tensor& frames, int64_t grid);

void SavePatchEncoder(const PatchEncoder& encoder, const std::string& path);
PatchEncoder LoadPatchEncoder(const std::string& path);  // throws core::RuntimeError naming path

// Wraps a trained encoder (frozen here).
std::unique_ptr<Backbone> MakeBackbone(PatchEncoder encoder);
// A TorchScript module whose forward takes B x 3 x S x S (ImageNet-normalised when normalize)
// and returns B x P x D or B x D x h x w. P and D are found by one forward pass at load.
std::unique_ptr<Backbone> LoadTorchScriptBackbone(const std::string& path, int64_t image_size = 224,
                                                  bool normalize = true);
// A file saved by SavePatchEncoder, else a TorchScript file.
std::unique_ptr<Backbone> LoadBackbone(const std::string& path);

}  // namespace anyact::learning::lam
