// The project's two tiers of invariant checks.
//
// GRAINLOG_ASSERT(condition, what): always on, for checks that cost
// nothing beside the work around them (a bound, a size, a count). A broken
// invariant is a bug, not an input error: it prints the condition, where
// and what, and aborts (a core file and the sanitizers' report show the rest).
//
// kValidate: true where the build asks for the expensive checks (CMake
// option GRAINLOG_VALIDATE, on in the sanitizer build): whole-structure
// checks that cost a pass over the data every step (the contact store, the
// threads' partition, the grain ids; engine/physics/src/validation.h).
#pragma once

namespace grainlog {

[[noreturn]] void assertionFailed(const char* condition, const char* file, int line, const char* what);

#if defined(GRAINLOG_VALIDATE)
inline constexpr bool kValidate = true;
#else
inline constexpr bool kValidate = false;
#endif

}  // namespace grainlog

#define GRAINLOG_ASSERT(condition, what) \
  ((condition) ? static_cast<void>(0) : ::grainlog::assertionFailed(#condition, __FILE__, __LINE__, what))
