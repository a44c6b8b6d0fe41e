#pragma once
// The motion texture is below synthesis now (core/texture.h), so analysis can read it too.
// This header keeps the synthesis files that still include it by this name compiling while
// the parallel branches of issue 15 merge; include core/texture.h in new code.
#include "core/texture.h"
