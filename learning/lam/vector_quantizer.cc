#include "learning/lam/vector_quantizer.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace anyact::learning::lam {

void VectorQuantizerOptions::Validate() const {
  auto bad = [](const char* key, auto value, const char* why) {
    throw core::ConfigError("vector quantizer", key, std::to_string(value), why);
  };
  if (num_codes < 2) bad("num_codes", num_codes, "must be >= 2");
  if (code_dim < 1) bad("code_dim", code_dim, "must be >= 1");
  if (!(commitment >= 0) || !std::isfinite(commitment))
    bad("commitment", commitment, "must be >= 0");
  if (dead_after_batches < 0) bad("dead_after_batches", dead_after_batches, "must be >= 0");
}

VectorQuantizerImpl::VectorQuantizerImpl(const VectorQuantizerOptions& options)
    : options_(options) {
  options_.Validate();
  // Uniform in +-1/K, as VQ-VAE implementations initialise their embedding tables.
  const double r = 1.0 / static_cast<double>(options_.num_codes);
  codebook_ = register_parameter(
      "codebook", torch::empty({options_.num_codes, options_.code_dim}).uniform_(-r, r));
  usage_ = register_buffer("usage", torch::zeros({options_.num_codes}, torch::kInt64));
  idle_batches_ =
      register_buffer("idle_batches", torch::zeros({options_.num_codes}, torch::kInt64));
  initialized_ = register_buffer("initialized",
                                 torch::full({}, options_.init_from_data ? 0 : 1, torch::kInt64));
}

VqOutput VectorQuantizerImpl::forward(const torch::Tensor& z) {
  TORCH_CHECK(z.dim() >= 1 && z.size(-1) == options_.code_dim, "vector quantizer: last dim of z ",
              z.sizes(), " is not code_dim ", options_.code_dim);
  const torch::Tensor flat = z.reshape({-1, options_.code_dim});
  if (is_training() && !frozen_ && initialized_.item<int64_t>() == 0 && flat.size(0) > 0) {
    torch::NoGradGuard no_grad;
    const torch::Tensor pick = torch::randint(flat.size(0), {options_.num_codes}, torch::kInt64);
    codebook_.copy_(flat.detach().index_select(0, pick).to(codebook_.dtype()));
    initialized_.fill_(1);
  }
  // Squared distances ||z||^2 - 2 z.e + ||e||^2, without building an N x K x D tensor.
  torch::Tensor indices;
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor e = codebook_.detach();
    const torch::Tensor d = flat.detach().pow(2).sum(1, true) - 2 * flat.detach().matmul(e.t()) +
                            e.pow(2).sum(1).unsqueeze(0);
    indices = d.argmin(1);
  }
  const torch::Tensor q = codebook_.index_select(0, indices).view(z.sizes());

  VqOutput out;
  out.codebook_loss = torch::mse_loss(q, z.detach());
  out.commitment_loss = options_.commitment * torch::mse_loss(z, q.detach());
  out.loss = out.codebook_loss + out.commitment_loss;
  out.quantized = z + (q - z).detach();  // straight-through: forward q, backward identity
  auto index_shape = z.sizes().vec();
  index_shape.pop_back();
  out.indices = indices.view(index_shape);

  if (is_training() && !frozen_) {
    torch::NoGradGuard no_grad;
    const torch::Tensor counts = torch::bincount(indices, {}, options_.num_codes);
    usage_ += counts;
    idle_batches_ += 1;
    idle_batches_.masked_fill_(counts > 0, 0);
    if (options_.dead_after_batches > 0) RestartDeadCodes(flat);
  }
  return out;
}

VqOutput VectorQuantizerImpl::Lookup(const torch::Tensor& indices) const {
  TORCH_CHECK(indices.scalar_type() == torch::kInt64, "vector quantizer: ids must be int64");
  TORCH_CHECK(indices.numel() == 0 || (indices.min().item<int64_t>() >= 0 &&
                                       indices.max().item<int64_t>() < options_.num_codes),
              "vector quantizer: ids outside 0..", options_.num_codes - 1);
  auto shape = indices.sizes().vec();
  shape.push_back(options_.code_dim);
  VqOutput out;
  out.indices = indices;
  out.quantized = codebook_.detach().index_select(0, indices.flatten()).view(shape);
  out.codebook_loss = out.commitment_loss = out.loss = torch::zeros({}, codebook_.options());
  return out;
}

int64_t VectorQuantizerImpl::RestartDeadCodes(const torch::Tensor& z_flat) {
  if (frozen_ || options_.dead_after_batches == 0 || z_flat.size(0) == 0) return 0;
  torch::NoGradGuard no_grad;
  const torch::Tensor dead = (idle_batches_ >= options_.dead_after_batches).nonzero().flatten();
  const int64_t n = dead.numel();
  if (n == 0) return 0;
  const torch::Tensor pick = torch::randint(z_flat.size(0), {n}, torch::kInt64);
  codebook_.index_copy_(0, dead, z_flat.detach().index_select(0, pick).to(codebook_.dtype()));
  idle_batches_.index_fill_(0, dead, 0);
  return n;
}

void VectorQuantizerImpl::SetFrozen(bool frozen) {
  frozen_ = frozen;
  codebook_.set_requires_grad(!frozen);
}

CodeUsage UsageOf(const torch::Tensor& indices, int64_t num_codes) {
  CodeUsage usage(num_codes);
  if (indices.numel() == 0) return usage;
  const torch::Tensor counts =
      torch::bincount(indices.flatten().to(torch::kInt64), {}, num_codes).contiguous();
  const auto c = counts.accessor<int64_t, 1>();
  for (int64_t k = 0; k < c.size(0); ++k) usage.Add(k, c[k]);
  return usage;
}

double VectorQuantizerImpl::Perplexity(const torch::Tensor& indices) const {
  return UsageOf(indices, options_.num_codes).Perplexity();
}

int64_t VectorQuantizerImpl::CodesInUse() const { return (usage_ > 0).sum().item<int64_t>(); }

void VectorQuantizerImpl::ResetUsage() {
  torch::NoGradGuard no_grad;
  usage_.zero_();
}

}  // namespace anyact::learning::lam
