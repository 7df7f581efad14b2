#include "learning/lam/code_usage.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace anyact::learning::lam {

CodeUsage::CodeUsage(int64_t num_codes) : counts_(static_cast<size_t>(num_codes), 0) {}

void CodeUsage::Add(int64_t code, int64_t count) {
  if (code < 0) throw std::invalid_argument("code usage: negative code " + std::to_string(code));
  if (static_cast<size_t>(code) >= counts_.size()) counts_.resize(static_cast<size_t>(code) + 1);
  counts_[static_cast<size_t>(code)] += count;
}

void CodeUsage::Merge(const CodeUsage& other) {
  for (size_t k = 0; k < other.counts_.size(); ++k) {
    if (other.counts_[k] != 0) Add(static_cast<int64_t>(k), other.counts_[k]);
  }
}

int64_t CodeUsage::InUse() const {
  int64_t n = 0;
  for (int64_t c : counts_) n += c > 0 ? 1 : 0;
  return n;
}

int64_t CodeUsage::Total() const {
  int64_t n = 0;
  for (int64_t c : counts_) n += c;
  return n;
}

double CodeUsage::Perplexity() const {
  const double total = static_cast<double>(Total());
  if (total <= 0) return 0;
  double h = 0;
  for (int64_t c : counts_) {
    if (c > 0) h -= c / total * std::log(c / total);
  }
  return std::exp(h);
}

}  // namespace anyact::learning::lam
