#pragma once
// Eigen's dense modules (decompositions, eigenvalues) besides its core, included through here
// for the reason core/eigen.h gives: GCC 12's false uninitialized reports inside Eigen's
// AVX-512 packet code are switched off around Eigen's headers only.
#include "core/eigen.h"
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <Eigen/Dense>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
