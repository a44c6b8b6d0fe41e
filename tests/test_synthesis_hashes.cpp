// One seed, the same walk on any machine: every method's output texture for seed 1 on a real
// clip has a fixed hash (FNV-1a over the bytes of its values, in column-major order). The
// draws go through motex::Random (core/random.h), not the standard library's distributions,
// whose numbers differ between library versions; a changed hash here means a changed walk.
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstdio>
#include <optional>

#include "core/io/motion_file.h"
#include "core/synth/synthesis.h"
#include "support.h"

using namespace motex;
using namespace motex::test;

namespace {

std::uint64_t fnv1a(const TextureMatrix& values) {
    std::uint64_t hash = 0xcbf29ce484222325ull;
    const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
    for (size_t i = 0; i < static_cast<size_t>(values.size()) * sizeof(double); ++i) {
        hash ^= bytes[i];
        hash *= 0x100000001b3ull;
    }
    return hash;
}

struct ExpectedHash {
    Method method;
    std::optional<std::uint64_t> hash;  // nullopt: not fixed yet, the run only prints it
};

// One line per method. pixel and joint are printed only: their shared per-sample search is
// being rewritten beside this change, and the lead fixes their values after the merge.
const ExpectedHash kExpected[] = {
    {Method::Patch, 0x4aa96d999ea87cb7ull},  // the same as with std::uniform_int_distribution (libstdc++ 12)
    {Method::Tile, 0x63f43e28230af4d7ull},   // the same as with std::uniform_int_distribution (libstdc++ 12)
    {Method::Pca, 0x737a667c89da5e6aull},    // was 0xeaf3ad2d7bfc95b2 with std::normal_distribution
    {Method::Pixel, std::nullopt},           // the lead fixes it after the merge
    {Method::Joint, std::nullopt},           // the lead fixes it after the merge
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
        Result<SynthesisResult> result = synthesize({*clip}, settings);
        REQUIRE(result.ok());
        const std::uint64_t hash = fnv1a(result->output.values);
        char hex[19];
        std::snprintf(hex, sizeof hex, "0x%016llx", static_cast<unsigned long long>(hash));
        WARN(method_name(expected.method) << " seed 1: " << hex);
        if (expected.hash) CHECK(hash == *expected.hash);
    }
}
