#pragma once
// Eigen's dense core, included through here rather than as <Eigen/Core> directly.
//
// With -march=native on an AVX-512 CPU, GCC 12 reports uninitialized reads inside Eigen's
// packet code (ptranspose's _mm256_undefined_pd in the GEMM packing) that are not there.
// These warnings are issued after inlining, at the intrinsics' location; GCC honours the
// pragma state anywhere along the inlining chain, and the chain passes through Eigen's
// headers, so switching them off around the include silences Eigen alone: motex's own code
// keeps -Wuninitialized and -Wmaybe-uninitialized.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <Eigen/Core>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
