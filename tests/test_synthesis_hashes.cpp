// One seed, the same walk on any machine: every method's output texture for seed 1 on a real
// clip has a fixed hash (FNV-1a over its values rounded to 1e-6, in column-major order: the
// last bits of a blended or decoded value may differ between CPUs' vector paths, the walk
// itself may not). The
// draws go through motex::Random (core/random.h), not the standard library's distributions,
// whose numbers differ between library versions; a changed hash here means a changed walk.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "core/io/motion_file.h"
#include "core/synth/synthesis.h"
#include "support.h"

using namespace motex;
using namespace motex::test;

namespace {

std::uint64_t fnv1a(const TextureMatrix& values) {
    std::uint64_t hash = 0xcbf29ce484222325ull;
    for (Eigen::Index i = 0; i < values.size(); ++i) {
        const auto micro = static_cast<std::uint64_t>(std::llround(values.data()[i] * 1e6));
        for (int byte = 0; byte < 8; ++byte) {
            hash ^= (micro >> (8 * byte)) & 0xffu;
            hash *= 0x100000001b3ull;
        }
    }
    return hash;
}

struct ExpectedHash {
    Method method;
    std::uint64_t hash;
    double transition = kDefaultTransitionSeconds;  // pixel and joint
};

// One line per method, and pixel and joint once more with transitions of 0.2 s (transition 0,
// the default, is the search as it was before them, bit for bit).
// Against the draws of libstdc++ 12's distributions before Random: patch, tile and pixel come
// out the same (Random::index maps a 64-bit draw as uniform_int_distribution does there); pca
// differs through its normals (Random::normal), joint through the coherence it now shares
// with pixel.
const ExpectedHash kExpected[] = {
    {Method::Patch, 0x18461bb8ca1e8fa2ull},      {Method::Tile, 0xf7d0a9170876a84bull},
    {Method::Pca, 0x522e7ac325be9aa8ull},        {Method::Pixel, 0x4cc56b81b62a5686ull, 0.0},
    {Method::Joint, 0x402835b6d5f3f692ull, 0.0}, {Method::Pixel, 0x2b47d180779c8df7ull, 0.2},
    {Method::Joint, 0x8f4ac86ef438806full, 0.2}, {Method::Multiscale, 0x887f5dbd5e581379ull},
};

}  // namespace

TEST_CASE("seed 1 gives a fixed output texture for every method on 07_05") {
    LoadOptions options;
    options.drop_synthetic_rest_frame = true;
    Result<Motion> clip = load_motion(mocap("cmu-bvh/motion-viewer/07_05.bvh"), options);
    REQUIRE(clip.ok());
    for (const ExpectedHash& expected : kExpected) {
        SynthesisSettings settings;
        settings.method = expected.method;
        settings.frames = 600;
        settings.seed = 1;
        settings.cleanup = false;
        settings.transition = expected.transition;
        Result<SynthesisResult> result = synthesize({*clip}, settings);
        REQUIRE(result.ok());
        const std::uint64_t hash = fnv1a(result->output.values);
        char hex[19];
        std::snprintf(hex, sizeof hex, "0x%016llx", static_cast<unsigned long long>(hash));
        WARN(method_name(expected.method) << " seed 1, transition " << expected.transition << ": " << hex);
        CHECK(hash == expected.hash);
    }
}
