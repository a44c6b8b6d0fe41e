// A run control reaches inside the methods: a cancel from another thread in the middle of a
// long run (20000 frames of 07_05) ends it within 20 ms, and the progress a caller reads goes
// from 0 to 1 without going back.
#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <thread>
#include <vector>

#include "cancel_support.h"
#include "core/io/motion_file.h"
#include "core/synth/synthesis.h"
#include "support.h"

using namespace motex;
using namespace motex::test;

namespace {

using Clock = std::chrono::steady_clock;

const Motion& walk_0705() {
    static const Motion walk = [] {
        LoadOptions options;
        options.drop_synthetic_rest_frame = true;
        Result<Motion> m = load_motion(mocap("cmu-bvh/motion-viewer/07_05.bvh"), options);
        REQUIRE(m.ok());
        return std::move(*m);
    }();
    return walk;
}

// Long enough to cancel in the middle of the method stage. At kMaxSynthesisFrames the
// latency is mostly giving back the output's memory (about 6 to 30 ms on a loaded 2-core
// machine, against about 2 ms here), not the checks.
constexpr int kLongRunFrames = 20000;

SynthesisSettings long_run(Method method) {
    SynthesisSettings settings;
    settings.method = method;
    settings.frames = kLongRunFrames;
    settings.cleanup = false;
    return settings;
}

}  // namespace

TEST_CASE("a cancel in the middle of a long patch, tile or pca run returns within 20 ms", "[synth][run_control]") {
    for (Method method : {Method::Patch, Method::Tile, Method::Pca}) {
        INFO(method_name(method));
        const SynthesisSettings settings = long_run(method);
        const auto run = [&](RunControl& control) { return synthesize({walk_0705()}, settings, &control); };
        const double best_ms = best_cancel_latency_ms(run, 0.2, 3, [&](const CancelledRun& attempt) {
            CHECK_FALSE(attempt.finished_first);
            CHECK(attempt.cancelled);
            CHECK(attempt.progress_at_cancel < 0.9);  // inside the method stage, not after it
            WARN(method_name(method) << ": cancelled at progress " << attempt.progress_at_cancel << ", returned "
                                     << attempt.latency_ms << " ms after the cancel");
        });
        CHECK(best_ms < test::kCancelBoundMs);
    }
}

TEST_CASE("a cancel during the foot cleanup returns cancelled", "[synth][run_control]") {
    SynthesisSettings settings;
    settings.method = Method::Patch;
    settings.frames = kLongRunFrames;
    settings.cleanup = true;
    const CancelledRun run =
        cancel_mid_run([&](RunControl& control) { return synthesize({walk_0705()}, settings, &control); },
                       0.96);  // the cleanup: last 5 %
    REQUIRE_FALSE(run.finished_first);
    CHECK(run.cancelled);
    CHECK(run.progress_at_cancel >= 0.95);
    WARN("cleanup: returned " << run.latency_ms << " ms after the cancel (checked once per foot pass)");
}

TEST_CASE("progress rises from 0 to 1 and never goes back", "[synth][run_control]") {
    for (Method method : {Method::Patch, Method::Tile, Method::Pca}) {
        INFO(method_name(method));
        SynthesisSettings settings = long_run(method);
        settings.frames = 50000;
        settings.cleanup = method == Method::Patch;  // one run through every stage
        RunControl control;
        std::atomic<bool> done{false};
        bool ok = false;
        std::thread worker([&] {
            ok = synthesize({walk_0705()}, settings, &control).ok();
            done.store(true);
        });
        std::vector<double> samples{control.progress()};
        while (!done.load()) {
            samples.push_back(control.progress());
            std::this_thread::sleep_for(std::chrono::microseconds(100));
        }
        worker.join();
        samples.push_back(control.progress());
        REQUIRE(ok);
        CHECK(samples.front() >= 0.0);
        CHECK(std::is_sorted(samples.begin(), samples.end()));
        CHECK(samples.back() == 1.0);
        // The method stage reports as it goes, not only at its end.
        const auto inside = std::count_if(samples.begin(), samples.end(), [](double p) { return p > 0.1 && p < 0.85; });
        WARN(samples.size() << " samples, " << inside << " inside the method stage");
        CHECK(inside > 0);
    }
}
