// Whole-structure checks of the step's data (vocabulary/assertions.h's
// expensive tier): each returns what is wrong, or an empty string. The
// simulation runs them every step where kValidate is on (the sanitizer
// build); tests run them on purpose-broken data.
#pragma once

#include <cstddef>
#include <string>

#include "grainlog/engine/physics/contact_forces.h"
#include "grainlog/engine/physics/contact_store.h"
#include "grainlog/engine/physics/grains.h"

namespace grainlog {

// Keys ascending and unique, each the key of its two grains' ids, i and j
// distinct storage indices, every per-pair array of the same length, and
// each grain's row listing exactly its pairs in ascending order.
std::string contactStoreProblem(const ContactStore& contacts, const Grains& grains);

// Grain ids unique, and each grain array of the same length.
std::string grainProblem(const Grains& grains);

// The shares cover the chunks of `pair_count` pairs in order, a grain is
// shared exactly when its pairs lie in two shares, and each shared grain's
// slots are its own.
std::string scatterPlanProblem(const ScatterPlan& plan, const ContactStore& contacts, size_t grain_count);

}  // namespace grainlog
