#pragma once
// The one place for torch's and OpenBLAS's thread pools. Measured on 2 busy cores: transformer
// steps run best with torch's pool at 1 thread and OpenBLAS (the matmuls) at all cores, while the
// backbone's convolutions need torch's own pool (about 10x the frames/s at 2 threads). Two full
// pools fight.

namespace anyact::learning::lam {

enum class ComputePhase { kConvolution, kTransformer };
void UseThreadsFor(ComputePhase phase, int threads);

}  // namespace anyact::learning::lam
