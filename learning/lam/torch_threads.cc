#include "learning/lam/torch_threads.h"

#include <dlfcn.h>

#include <torch/torch.h>

namespace anyact::learning::lam {

void UseThreadsFor(ComputePhase phase, int threads) {
  using SetThreads = void (*)(int);
  // Looked up at run time: libtorch may be linked against another BLAS.
  auto* openblas = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  if (openblas) openblas(threads);
  torch::set_num_threads(phase == ComputePhase::kConvolution || !openblas ? threads : 1);
}

}  // namespace anyact::learning::lam
