// Must not compile: the raytrace engine knows nothing of walks.
#include "solver/model/timeline.h"
