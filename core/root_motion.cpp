#include "core/root_motion.h"
