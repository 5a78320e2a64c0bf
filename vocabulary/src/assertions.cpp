#include "grainlog/vocabulary/assertions.h"

#include <cstdio>
#include <cstdlib>

namespace grainlog {

void assertionFailed(const char* condition, const char* file, int line, const char* what) {
  std::fprintf(stderr, "grainlog: internal error at %s:%d: %s (%s does not hold); please report it\n", file, line, what,
               condition);
  std::abort();
}

}  // namespace grainlog
