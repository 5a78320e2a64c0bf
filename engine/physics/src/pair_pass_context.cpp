#include "grainlog/engine/physics/pair_pass_context.h"

#include "vector_pairs.h"

namespace grainlog {

bool usesVectorKernel(PairKernel kernel, Precision precision, const ContactLaw& law) {
  return kernel == PairKernel::kVector && precision == Precision::kDouble && vectorKernelCovers(law);
}

bool PairPassContext::onVectors() const {
  return usesVectorKernel(kernel, precision, law);
}

}  // namespace grainlog
