// The Editor of the app's editing model (app/model/editor) over a real clip: edits through
// commands, and the PCA slider drag as the panel does it.
#include <catch2/catch.hpp>

#include "app/model/editor.h"
#include "core/analysis/strides.h"
#include "core/root_motion.h"
#include "support.h"

using namespace motex;
using namespace motex::app;
using namespace motex::test;

namespace {

const std::string kWalk = "cmu-bvh/motion-viewer/07_05.bvh";  // 517 frames at 120 fps (+ a T-pose the editor drops)

}  // namespace

TEST_CASE("the editor edits a real walk through commands", "[app-model][editor]") {
    Editor editor;
    REQUIRE(editor.open_clip(mocap(kWalk)));
    REQUIRE(editor.current_frame_count() == 517);
    CHECK(editor.history().name(0) == "Open 07_05.bvh");

    REQUIRE(editor.add_mark(120));
    REQUIRE(editor.add_mark(300));
    REQUIRE(editor.move_mark(120, 130));
    CHECK(editor.state().current_clip()->marks == std::vector<int>{130, 300});
    CHECK(editor.undo());
    CHECK(editor.state().current_clip()->marks == std::vector<int>{120, 300});

    SECTION("detected marks are right-foot touchdowns one stride period apart") {
        REQUIRE(editor.detect_marks());
        // The file's T-pose frame is left out, so these are `motex-cli analyze`'s boundaries
        // (135, 322, 507); the strides match the clip's own cycle period (188 frames).
        const std::vector<int> marks = editor.state().current_clip()->marks;
        CHECK(marks == std::vector<int>{135, 322, 507});
        REQUIRE(marks.size() == 3);
        const CyclePeriod period = detect_cycle_period(*editor.current_motion());
        REQUIRE(period.found);
        CHECK(marks[1] - marks[0] == Approx(period.frames).epsilon(0.05));
        CHECK(marks[2] - marks[1] == Approx(period.frames).epsilon(0.05));
        CHECK(editor.history().name(editor.history().position() - 1) == "Detect strides (3 marks)");
        editor.undo();
        CHECK(editor.state().current_clip()->marks == std::vector<int>{120, 300});
    }
    SECTION("trim and in place shape the exported motion") {
        REQUIRE(editor.set_trim(10, 100));
        REQUIRE(editor.set_in_place(true));
        Result<Motion> edited = editor.edited_motion();
        REQUIRE(edited);
        CHECK(edited->frame_count() == 91);
        const Motion& source = *editor.current_motion();
        const int root = root_motion_joint(source);
        const int x = source.column_of(root, ChannelType::Xposition),
                  y = source.column_of(root, ChannelType::Yposition);
        CHECK(edited->frames.col(x).maxCoeff() == edited->frames.col(x).minCoeff());
        // Height still moves (the walk's bob), and it is the source's frame 10 onwards.
        CHECK(edited->frames(0, y) == source.frames(10, y));
        CHECK(edited->frames.col(y).maxCoeff() > edited->frames.col(y).minCoeff());
        // The whole clip again is stored as "to the end".
        REQUIRE(editor.set_trim(0, 516));
        CHECK(editor.state().current_clip()->trim_last == -1);
    }
    SECTION("bad edits are errors and change nothing") {
        const DocumentState before = editor.state();
        const size_t steps = editor.history().size();
        const Status past_end = editor.add_mark(517);
        REQUIRE_FALSE(past_end);
        CHECK(past_end.error().message == "expected a frame between 0 and 516, got 517");
        CHECK_FALSE(editor.add_mark(120));
        CHECK_FALSE(editor.remove_mark(121));
        CHECK_FALSE(editor.move_mark(120, 300));
        CHECK_FALSE(editor.move_mark(-1, 3));
        CHECK_FALSE(editor.set_trim(50, 40));
        CHECK_FALSE(editor.set_parameter("neighborhood", "0"));
        CHECK_FALSE(editor.set_parameter("neighbourhood", "5"));
        const Status missing = editor.open_clip("/no/such/walk.bvh");
        REQUIRE_FALSE(missing);
        CHECK(missing.error().to_string().find("walk.bvh") != std::string::npos);
        CHECK(editor.state() == before);
        CHECK(editor.history().size() == steps);
    }
}

namespace {

Result<SynthesisResult> synthesize_request(const Editor& editor) {
    Result<SynthesisRequest> request = editor.synthesis_request();
    if (!request) return request.error();
    std::vector<Motion> clips;
    for (const auto& clip : request->clips) clips.push_back(*clip);
    return synthesize(clips, request->settings);
}

}  // namespace

TEST_CASE("a PCA slider drag is one undo step and moves the synthesized strides", "[app-model][undo][pca]") {
    // What the PCA panel does while a slider is dragged: one drag id, a new coefficient list
    // per mouse move.
    Editor editor;
    REQUIRE(editor.open_clip(mocap(kWalk)));
    REQUIRE(editor.set_parameter("method", "pca"));
    REQUIRE(editor.set_parameter("frames", "600"));
    const std::size_t steps = editor.history().size();
    Result<SynthesisResult> random = synthesize_request(editor);
    REQUIRE(random);

    const int drag = editor.new_drag_id();
    // 07_05's whole strides give the model one component (k strides give at most k-1).
    for (const char* coefficients : {"0.5", "1", "1.5", "2"}) REQUIRE(editor.set_parameter("pca", coefficients, drag));
    CHECK(editor.history().size() == steps + 1);
    CHECK(editor.state().synthesis.pca_coefficients == std::vector<double>{2.0});
    Result<SynthesisResult> dragged = synthesize_request(editor);
    REQUIRE(dragged);
    CHECK(dragged->motion.frame_count() == 600);
    CHECK(dragged->motion.frames.allFinite());
    // Two sigma along the component is no random draw: the walk differs.
    CHECK((dragged->motion.frames - random->motion.frames).cwiseAbs().maxCoeff() > 1.0);

    REQUIRE(editor.undo());
    CHECK(editor.state().synthesis.pca_coefficients.empty());
    Result<SynthesisResult> undone = synthesize_request(editor);
    REQUIRE(undone);
    CHECK(undone->motion.frames == random->motion.frames);
}
