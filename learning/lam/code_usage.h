#pragma once
// How a codebook is used: tokens per code, codes in use, perplexity. Torch-free, so the dataset
// tools can count stored labels without the model headers.
//
//   CodeUsage u(16);
//   for (int32_t c : labels.tokens) u.Add(c);
//   u.InUse();        // codes chosen at least once
//   u.Perplexity();   // exp(entropy): 16 for a uniform assignment, 1 for collapse

#include <cstdint>
#include <vector>

namespace anyact::learning::lam {

class CodeUsage {
 public:
  explicit CodeUsage(int64_t num_codes = 0);
  // Counts `count` more tokens of `code`; the range grows to hold it. Throws for a negative code.
  void Add(int64_t code, int64_t count = 1);
  void Merge(const CodeUsage& other);  // adds other's counts
  int64_t InUse() const;
  int64_t Total() const;
  double Perplexity() const;  // 0 when nothing was counted
  const std::vector<int64_t>& counts() const { return counts_; }

 private:
  std::vector<int64_t> counts_;
};

}  // namespace anyact::learning::lam
