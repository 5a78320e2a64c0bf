// Must not build: the threads' runtime knows nothing of the physics.
#include "grainlog/engine/physics/simulation.h"
