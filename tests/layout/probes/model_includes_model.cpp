// Must compile: the control for the probes that must not (the probe set-up itself works).
#include "solver/model/timeline.h"
