// Must not build: reanalysis's export layer sits below its reductions layer
// (ARCHITECTURE.md), and its library does not see their headers. Layers.* in
// tests/CMakeLists.txt.
#include "grainlog/reanalysis/reductions/sweep.h"
