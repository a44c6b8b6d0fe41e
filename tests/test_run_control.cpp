// A run control reaches inside the methods: a cancel from another thread in the middle of a
// long run (20000 frames of 07_05) ends it within 20 ms, and the progress a caller reads goes
// from 0 to 1 without going back.
#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <thread>
#include <vector>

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

struct CancelledRun {
    bool finished_first = false;      // the run ended before the method stage was under way
    bool cancelled = false;           // it returned cancelled_error()
    double progress_at_cancel = 0.0;  // where it was when cancelled
    double latency_ms = 0.0;          // from the cancel to synthesize() returning
};

// Starts `settings` on a worker thread, cancels it once its progress passes `cancel_at`
// (inside the method stage) and measures how long the run takes to return after that.
CancelledRun cancel_mid_run(const SynthesisSettings& settings, double cancel_at) {
    RunControl control;
    std::atomic<bool> done{false};
    Clock::time_point returned;
    bool cancelled = false;
    std::thread worker([&] {
        Result<SynthesisResult> result = synthesize({walk_0705()}, settings, &control);
        returned = Clock::now();
        cancelled = !result.ok() && is_cancelled(result.error());
        done.store(true);
    });
    while (!done.load() && control.progress() < cancel_at) std::this_thread::sleep_for(std::chrono::microseconds(50));
    CancelledRun run;
    run.finished_first = done.load();
    run.progress_at_cancel = control.progress();
    const Clock::time_point cancel_time = Clock::now();
    control.cancel();
    worker.join();
    run.cancelled = cancelled;
    run.latency_ms = std::chrono::duration<double, std::milli>(returned - cancel_time).count();
    return run;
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
    // The best of three: on a loaded machine one attempt can lose its core for longer than
    // the run needs to see the cancel; all three are printed.
    for (Method method : {Method::Patch, Method::Tile, Method::Pca}) {
        INFO(method_name(method));
        double best_ms = 1e9;
        for (int attempt = 0; attempt < 3; ++attempt) {
            const CancelledRun run = cancel_mid_run(long_run(method), 0.2);
            REQUIRE_FALSE(run.finished_first);
            CHECK(run.cancelled);
            CHECK(run.progress_at_cancel < 0.9);  // inside the method stage, not after it
            WARN(method_name(method) << ": cancelled at progress " << run.progress_at_cancel << ", returned "
                                     << run.latency_ms << " ms after the cancel");
            best_ms = std::min(best_ms, run.latency_ms);
        }
        CHECK(best_ms < 20.0);
    }
}

TEST_CASE("a cancel during the foot cleanup returns cancelled", "[synth][run_control]") {
    SynthesisSettings settings;
    settings.method = Method::Patch;
    settings.frames = kLongRunFrames;
    settings.cleanup = true;
    const CancelledRun run = cancel_mid_run(settings, 0.96);  // the cleanup is the last 5 %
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
