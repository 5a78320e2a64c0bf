// Must not build: reanalysis's reductions layer sits below its ensembles layer
// (ARCHITECTURE.md), and its library does not see their headers. Layers.* in
// tests/CMakeLists.txt.
#include "grainlog/reanalysis/ensembles/collapse_fit.h"
