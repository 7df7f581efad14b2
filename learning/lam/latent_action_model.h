#pragma once
// The latent action model of UniVLA (section III-A) at small scale. An inverse-dynamics encoder
// (spatial-temporal transformer over the patch features of o_t and o_t+k plus N learnable action
// queries) yields N action tokens, vector-quantised; a forward-dynamics decoder (spatial
// transformer) predicts the patch features of o_t+k from those of o_t and the quantised tokens.
//   Stage 1: the instruction conditions encoder and decoder; codebook = task-irrelevant change.
//   Stage 2: stage-1 queries and quantiser frozen; N new queries and a new codebook, no language:
//            the task-centric tokens. With frozen_ti_encoder the whole stage-1 encoder is a
//            frozen copy that still reads the instruction, so the TI tokens stay those of stage 1.
//   Genie-style ablation: stage 1 with language = false (one codebook for all change).
//
//   LatentActionModel s1(LamOptions{.vocab_size = tok.size()});
//   LamOutput out = s1->forward(o_t, o_tk, words);   // B x P x D, B x P x D, B x L
//   out.loss.backward();
//   LatentActionModel s2 = MakeStage2(s1);           // copies, then freezes the stage-1 parts
//   torch::Tensor tokens = s2->forward(o_t, o_tk).tc.indices;   // B x N task-centric codes

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "learning/lam/lam_blocks.h"
#include "learning/lam/vector_quantizer.h"

namespace anyact::learning::lam {

struct LamOptions {
  int stage = 1;             // 1 or 2
  bool language = true;      // stage 1 only: false is the Genie-style ablation
  int64_t feature_dim = 64;  // D of the backbone's patch features (input and target)
  int64_t num_patches = 64;  // P
  int64_t model_dim = 128;   // transformer width
  int64_t heads = 4;
  int64_t ff_dim = 256;
  int64_t encoder_blocks = 4;  // spatial-temporal blocks
  int64_t decoder_blocks = 4;  // spatial layers
  int64_t num_queries = 4;     // N action tokens per codebook
  int64_t num_codes = 16;      // |C|
  // Stage 2: the task-centric codebook's queries and codes; 0 takes the stage-1 sizes above. A
  // smaller stage-1 codebook than the task-centric one leaves stage 1 less room for the action.
  int64_t tc_queries = 0;
  int64_t tc_codes = 0;
  int64_t code_dim = 32;  // tokens are projected to this size for quantisation
  double commitment = 0.25;
  int64_t dead_after_batches = 50;
  double dropout = 0.0;
  int64_t vocab_size = 0;  // WordTokenizer::size(); needed when language
  int64_t max_words = 24;
  int64_t text_layers = 2;
  // What the decoder predicts of o_t+k: 0 = its backbone features (the paper), else the size of
  // a target patch given to forward (the pixel-target ablation: 3 x patch x patch values).
  int64_t target_dim = 0;
  // Feature targets only: the decoder predicts o_t+k - o_t and adds o_t, its last layer starting
  // at zero. Measured: without it a small model trained for minutes predicted worse than copying
  // o_t (feature MSE 0.0091 vs 0.0086), and its tokens carried nothing.
  bool residual = true;
  // The encoder reads o_t and o_t+k - o_t (an invertible map of the paper's (o_t, o_t+k)), so the
  // queries see the change at their first attention instead of assembling it across frames.
  // Measured without it: tokens that improved the prediction 30% but read ~0 R^2 of the action.
  bool difference_input = true;
  // Stage 2: the task-irrelevant tokens come from a frozen copy of the whole stage-1 encoder
  // (reading the instruction, as in stage 1), so they stay the stage-1 tokens and only the new
  // codebook can take up what the instruction no longer tells the decoder. Off: one encoder,
  // retrained for both query sets, as the paper's code does; the action can then move into the
  // frozen codebook.
  bool frozen_ti_encoder = false;
  void Validate() const;  // throws core::ConfigError naming the key and value
  // The encoder and decoder of this model are conditioned on the instruction.
  bool UsesLanguage() const { return stage == 1 && language; }
  // forward needs the instruction's word ids (stage 1 with language, or its frozen copy).
  bool ReadsWords() const { return UsesLanguage() || (stage == 2 && frozen_ti_encoder); }
  int64_t OutputDim() const { return target_dim > 0 ? target_dim : feature_dim; }
  int64_t TcQueries() const { return tc_queries > 0 ? tc_queries : num_queries; }
  int64_t TcCodes() const { return tc_codes > 0 ? tc_codes : num_codes; }
  // The sizes of the codebook whose tokens label the data: task-centric in stage 2, else stage 1.
  int64_t LabelQueries() const { return stage == 2 ? TcQueries() : num_queries; }
  int64_t LabelCodes() const { return stage == 2 ? TcCodes() : num_codes; }
};

struct LamOutput {
  torch::Tensor prediction;    // B x P x OutputDim(), the prediction of o_t+k
  torch::Tensor recon_loss;    // MSE to the target (undefined when a pixel model gets none)
  VqOutput ti;                 // stage-1 tokens (task-irrelevant; all change when language = false)
  std::optional<VqOutput> tc;  // stage-2 tokens (task-centric)
  torch::Tensor loss;          // recon + VQ terms of the trainable quantisers
};

class LatentActionModelImpl : public torch::nn::Module {
 public:
  // tokens_only: the encoder, text encoder and TI quantiser alone, no decoder (the frozen
  // stage-1 copy inside a frozen_ti_encoder stage 2, which only makes TI tokens).
  explicit LatentActionModelImpl(const LamOptions& options, bool tokens_only = false);

  // o_t, o_tk: B x P x D; words: B x L ids (required when ReadsWords, ignored otherwise);
  // target: B x P x target_dim for a pixel-target model (without one only the tokens are made);
  // ti_ids: B x N, a frozen_ti_encoder model's stage-1 code ids computed before (StageOneIds),
  // so the frozen encoder is not run again; words are then not needed.
  LamOutput forward(const torch::Tensor& o_t, const torch::Tensor& o_tk,
                    const torch::Tensor& words = {}, const torch::Tensor& target = {},
                    const torch::Tensor& ti_ids = {});
  // B x N stage-1 code ids of a frozen_ti_encoder model's frozen copy, without gradient: they
  // never change, so a trainer computes them once per pair and passes them to forward.
  torch::Tensor StageOneIds(const torch::Tensor& o_t, const torch::Tensor& o_tk,
                            const torch::Tensor& words);

  // Copies every parameter and buffer of src whose name and shape match (stage 1 -> stage 2).
  void CopyMatchingFrom(const LatentActionModelImpl& src);
  // A frozen_ti_encoder stage 2: copies into its frozen parts alone (the stage-1 copy, post_ti).
  void CopyFrozenFrom(const LatentActionModelImpl& src);
  // Stage 2: stage-1 queries, projections and codebook get no gradient and no restarts.
  void FreezeStage1();
  std::vector<torch::Tensor> TrainableParameters();
  // Keeps the frozen stage-1 copy (frozen_ti_encoder) in eval mode: it is never trained.
  void train(bool on = true) override;

  const LamOptions& options() const { return options_; }
  VectorQuantizer vq_ti() const { return stage1_ ? stage1_->vq_ti_ : vq_ti_; }
  VectorQuantizer vq_tc() const { return vq_tc_; }  // null in stage 1
  torch::Tensor queries_ti() const { return stage1_ ? stage1_->queries_ti_ : queries_ti_; }

 private:
  // B x Q x E action tokens from the encoder for the given Q x E queries.
  torch::Tensor Encode(const torch::Tensor& o_t, const torch::Tensor& o_tk,
                       const torch::Tensor& queries, const torch::Tensor& text,
                       const torch::Tensor& text_mask);
  // A stage-1 model's quantised tokens (the frozen copy's job in stage 2).
  VqOutput Stage1Tokens(const torch::Tensor& o_t, const torch::Tensor& o_tk,
                        const torch::Tensor& words);
  torch::Tensor Decode(const torch::Tensor& o_t, const torch::Tensor& actions,
                       const torch::Tensor& text, const torch::Tensor& text_mask);

  LamOptions options_;
  // Encoder.
  torch::nn::Linear enc_in_{nullptr};
  torch::Tensor enc_pos_, frame_emb_;      // P x E, 2 x E
  torch::Tensor queries_ti_, queries_tc_;  // N x E each
  torch::nn::ModuleList enc_blocks_{nullptr};
  torch::nn::LayerNorm enc_norm_{nullptr};
  // Quantisers, with projections to and from the code size.
  torch::nn::Linear pre_ti_{nullptr}, post_ti_{nullptr}, pre_tc_{nullptr}, post_tc_{nullptr};
  VectorQuantizer vq_ti_{nullptr}, vq_tc_{nullptr};
  // Language (stage 1).
  TextEncoder text_{nullptr};
  torch::nn::Linear enc_text_{nullptr}, dec_text_{nullptr};
  // Decoder.
  torch::nn::Linear dec_in_{nullptr}, dec_out_{nullptr};
  torch::Tensor dec_pos_, dec_action_pos_;  // P x E, (N + N_tc) x E
  torch::nn::ModuleList dec_layers_{nullptr};
  torch::nn::LayerNorm dec_norm_{nullptr};
  // Stage 2 with frozen_ti_encoder: the stage-1 model whose encoder makes the TI tokens.
  std::shared_ptr<LatentActionModelImpl> stage1_;
};
TORCH_MODULE(LatentActionModel);

// A stage-2 model initialised from a trained stage-1 model, stage-1 parts frozen (with
// frozen_ti_encoder, the stage-1 encoder and text encoder too). fresh (frozen_ti_encoder only):
// the TC encoder and the decoder start from new weights instead of stage 1's; only the frozen
// parts are copied. tc_queries, tc_codes: the new codebook's sizes (0: those of stage 1).
LatentActionModel MakeStage2(const LatentActionModel& stage1, bool frozen_ti_encoder = false,
                             bool fresh = false, int64_t tc_queries = 0, int64_t tc_codes = 0);

// Module parameters plus the options, in one file; Load throws core::RuntimeError naming path.
void SaveLam(const LatentActionModel& model, const std::string& path);
LatentActionModel LoadLam(const std::string& path);

}  // namespace anyact::learning::lam
