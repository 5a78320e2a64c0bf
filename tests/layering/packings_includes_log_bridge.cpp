// Must not build: packings sit below the log bridge, which uses them.
#include "grainlog/engine/log_bridge/state_capture.h"
