#pragma once
// The "pixel" method: Efros-Leung per channel (paper Sec. 3.1), with the neighbourhood across
// channels either physical (adjacent columns) or correlation-weighted (Sec. 4).
//
// Each new sample out[t][x] is chosen by comparing the synthesized neighbourhood (the
// previous n frames of the channels y around x) with the same window before every frame f of
// the inputs, and copying in[f][x] from a match within (1 + epsilon) of the best, by the shared
// per-sample search (core/synth/sample_search.h: seed block, replay guard, coherence, seeded
// draw). The search for x reads only the value in x's own column (a head angle never becomes
// a foot angle). The distance is
//     D_x(f) = sum_y w_xy sum_{i=1..n} g_i (out[t-i][y] - in[f-i][y])^2,
// g_i = exp(-(i-1)^2 / (2 (n/4)^2)) (the most recent frames weigh most; the oldest 0.0003x),
// measured on columns scaled to unit standard deviation over the inputs, so a root speed in
// length units per second and an angle in degrees count alike. Root deltas are columns like
// any other.
#include <cstdint>
#include <vector>

#include "core/eigen.h"
#include "core/error.h"
#include "core/synth/method.h"
#include "core/synth/settings.h"
#include "core/texture.h"

namespace motex {

struct PixelParams {
    int frames = 1200;      // output length (frames)
    int neighborhood = 20;  // n: previous frames compared
    Weighting weighting = Weighting::Correlation;
    int top_k = 0;             // correlation: keep only the k largest |rho_xy| per channel (x itself is one); 0 = all
    int physical_radius = 2;   // physical: channels within this many texture columns, weight 1
    double epsilon = 0.1;      // candidates within (1 + epsilon) of the best are drawn from
    bool brute_force = false;  // scan every candidate with the definition above; same output as the fast path
    int max_run = 0;           // consecutive input frames one channel may copy; 0 = half a second
    double transition = kDefaultTransitionSeconds;  // seconds a switch's offset decays over; 0 = none
    std::uint64_t seed = 1;
    // Threads for the fast path's distances (0 = the hardware's); the output is the same for any
    // count. 1 by default: on a loaded machine the per-frame hand-over costs more than it saves.
    int threads = 1;
};

// Gaussian lag weights g_1..g_n as above (g_1 = 1).
Eigen::VectorXd gaussian_lag_weights(int n);

// Keeps, in each row of `weights` (non-negative), the k largest entries and the diagonal's
// slot among them (ties to the lower index); zeroes the rest. k <= 0 or k >= cols keeps all.
Eigen::MatrixXd keep_top_k(const Eigen::MatrixXd& weights, int k);

// Grows a texture of params.frames frames from input.textures (one or several clips of one
// skeleton: same texture columns; the skeleton and strides are not read). Provenance names
// the (clip, frame) of every sample; `seams` lists the frames where some channel jumped.
// Fails when the inputs differ in columns, no clip is longer than the neighbourhood, a
// parameter is out of range, or `control` cancels (cancelled_error()). Deterministic for a
// given seed.
Result<MethodOutput> synthesize_pixel(const MethodInput& input, const PixelParams& params, RunControl& control);

}  // namespace motex
