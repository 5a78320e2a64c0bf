#include "grainlog/engine/integrator.h"

namespace grainlog {

KineticSums measureKinetic(const Grains& grains, int threads) {
  return chunkedReduce<KineticSums>(grains.size(), threads, [&](size_t begin, size_t end) {
    KineticSums sums;
    for (size_t k = begin; k < end; ++k) grain_update::addKinetic(sums, grains.state, grains.props, k);
    return sums;
  });
}

}  // namespace grainlog
