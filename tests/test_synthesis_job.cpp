// The live preview's worker (app/model/synthesis_job.h) on a real walk: a long run reports its
// progress and how long it has run (what the Synthesis window's progress bar shows), Cancel
// ends it without a result, and a newer request supersedes an older one.
#include <catch2/catch.hpp>
#include <chrono>
#include <memory>
#include <thread>

#include "app/model/synthesis_job.h"
#include "core/io/motion_file.h"
#include "support.h"

using namespace motex;
using namespace motex::app;
using namespace motex::test;

namespace {

using Clock = std::chrono::steady_clock;

std::shared_ptr<const Motion> walk_0705() {
    static const std::shared_ptr<const Motion> walk = [] {
        LoadOptions options;
        options.drop_synthetic_rest_frame = true;
        Result<Motion> m = load_motion(mocap("cmu-bvh/motion-viewer/07_05.bvh"), options);
        REQUIRE(m.ok());
        return std::make_shared<const Motion>(std::move(*m));
    }();
    return walk;
}

SynthesisRequest patch_request(int frames) {
    SynthesisRequest request;
    request.clips = {walk_0705()};
    request.settings.method = Method::Patch;
    request.settings.frames = frames;
    return request;
}

// Polls `condition` every millisecond for at most `limit`; true when it held.
template <class Condition>
bool eventually(Condition condition, std::chrono::milliseconds limit) {
    const auto end = Clock::now() + limit;
    while (Clock::now() < end) {
        if (condition()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return condition();
}

}  // namespace

TEST_CASE("a long preview run reports progress and running time, and Cancel ends it", "[app-model][synthesis-job]") {
    SynthesisJob job;
    CHECK(job.progress() == 0.0);
    CHECK(job.running_seconds() == 0.0);
    job.submit(patch_request(kMaxSynthesisFrames));
    REQUIRE(eventually([&] { return job.progress() > 0.1; }, std::chrono::seconds(60)));
    const double early = job.progress();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    CHECK(job.progress() >= early);
    CHECK(job.progress() < 1.0);
    CHECK(job.running_seconds() > 0.05);
    CHECK(job.busy());

    const auto cancelled_at = Clock::now();
    job.cancel();
    SynthesisOutcome outcome = job.wait();  // returns at once: nothing will be handed out
    CHECK_FALSE(outcome.result.ok());
    REQUIRE(eventually([&] { return !job.busy(); }, std::chrono::seconds(2)));
    const double stop_ms = std::chrono::duration<double, std::milli>(Clock::now() - cancelled_at).count();
    WARN("a cancelled 200000-frame patch preview stopped " << stop_ms << " ms after Cancel");
    CHECK(stop_ms < 500.0);
    CHECK(job.progress() == 0.0);
    CHECK(job.running_seconds() == 0.0);
    CHECK_FALSE(job.take_result().has_value());
}

TEST_CASE("after a cancel the job runs the next request to its result", "[app-model][synthesis-job]") {
    SynthesisJob job;
    job.submit(patch_request(kMaxSynthesisFrames));
    REQUIRE(eventually([&] { return job.progress() > 0.1; }, std::chrono::seconds(60)));
    job.cancel();
    const unsigned long long id = job.submit(patch_request(600));
    SynthesisOutcome outcome = job.wait();
    CHECK(outcome.id == id);
    REQUIRE(outcome.result.ok());
    CHECK(outcome.result->motion.frame_count() == 600);
}
