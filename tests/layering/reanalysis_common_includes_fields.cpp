// Must not build: reanalysis's common layer sits below its fields layer
// (ARCHITECTURE.md), and its library does not see their headers. Layers.* in
// tests/CMakeLists.txt.
#include "grainlog/reanalysis/fields/snapshot_view.h"
