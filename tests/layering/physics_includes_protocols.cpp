// Must not build: the physics sits below the protocols (ARCHITECTURE.md),
// and its library does not see their headers. Layers.* in tests/CMakeLists.txt.
#include "grainlog/engine/protocols/config.h"
