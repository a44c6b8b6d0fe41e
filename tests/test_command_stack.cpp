// The app's editing model without a window (app/model): commands and their undo stack, the
// Editor over a real clip, project files, autosave and the script interpreter.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/model/autosave.h"
#include "app/model/commands.h"
#include "app/model/editor.h"
#include "app/model/project_file.h"
#include "app/model/script.h"
#include "core/analysis/strides.h"
#include "core/io/atomic_file.h"
#include "core/root_motion.h"
#include "support.h"

using namespace motex;
using namespace motex::app;
using namespace motex::test;

namespace {

const std::string kWalk = "cmu-bvh/motion-viewer/07_05.bvh";  // 517 frames at 120 fps (+ a T-pose the editor drops)

DocumentState one_clip_state() {
    DocumentState state;
    state.clips.push_back(ClipState{"/clips/walk.bvh", {}, 0, -1});
    state.current = 0;
    return state;
}

std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The script host without a window: records what the script asked for.
struct RecordingHost : ScriptHost {
    int frame = -1;
    std::vector<std::string> shots;
    int lines = 0;
    Status show_frame(int f) override {
        frame = f;
        return Ok{};
    }
    Result<int> synthesize() override { return make_error("", "no synthesis without a window"); }
    Status export_synthesis(const std::string& path) override { return make_error(path, "nothing synthesized"); }
    Status screenshot(const std::string& path, std::optional<int> f) override {
        shots.push_back(path + (f ? "@" + std::to_string(*f) : ""));
        return Ok{};
    }
    void after_line(const ScriptLine&) override { ++lines; }
    void crash() override {}
};

Status run_text(Editor& editor, const std::string& text, std::string& log, RecordingHost& host) {
    Result<std::vector<ScriptLine>> lines = parse_script(text, "edit.script");
    if (!lines) return lines.error();
    return run_script(*lines, "edit.script", editor, host, log);
}

}  // namespace

TEST_CASE("the stack applies, undoes and redoes commands in order", "[app-model][undo]") {
    DocumentState state = one_clip_state();
    CommandStack stack;
    stack.push(make_add_mark(0, 50), state);
    stack.push(make_add_mark(0, 10), state);
    stack.push(make_add_mark(0, 30), state);
    CHECK(state.clips[0].marks == std::vector<int>{10, 30, 50});
    CHECK(stack.size() == 3);
    CHECK(stack.name(2) == "Add mark at 30");

    REQUIRE(stack.undo(state));
    CHECK(state.clips[0].marks == std::vector<int>{10, 50});
    REQUIRE(stack.undo(state));
    REQUIRE(stack.undo(state));
    CHECK(state.clips[0].marks.empty());
    CHECK_FALSE(stack.undo(state));
    REQUIRE(stack.redo(state));
    REQUIRE(stack.redo(state));
    CHECK(state.clips[0].marks == std::vector<int>{10, 50});

    // A new command after undo drops what could have been redone.
    stack.push(make_remove_mark(0, 10), state);
    CHECK(state.clips[0].marks == std::vector<int>{50});
    CHECK(stack.size() == 3);
    CHECK_FALSE(stack.redo(state));
    CHECK(stack.name(2) == "Remove mark at 10");

    stack.set_position(0, state);
    CHECK(state == one_clip_state());
    stack.set_position(99, state);
    CHECK(state.clips[0].marks == std::vector<int>{50});
}

TEST_CASE("the clean marker follows save, edits and undo", "[app-model][undo]") {
    DocumentState state = one_clip_state();
    CommandStack stack;
    CHECK(stack.is_clean());
    stack.push(make_add_mark(0, 5), state);
    CHECK_FALSE(stack.is_clean());
    stack.mark_clean();
    stack.push(make_set_in_place(state, true), state);
    CHECK_FALSE(stack.is_clean());
    stack.undo(state);
    CHECK(stack.is_clean());
    stack.undo(state);
    CHECK_FALSE(stack.is_clean());
    // Branching away from the saved state loses it for good.
    stack.push(make_add_mark(0, 7), state);
    CHECK_FALSE(stack.is_clean());
    stack.undo(state);
    CHECK_FALSE(stack.is_clean());
}

TEST_CASE("a drag of one mark is one undo step", "[app-model][undo]") {
    DocumentState state = one_clip_state();
    CommandStack stack;
    stack.push(make_add_mark(0, 30), state);
    stack.push(make_add_mark(0, 90), state);
    int from = 30;
    for (const int to : {31, 33, 36, 40}) {
        stack.push(make_move_mark(0, from, to, 7), state);
        from = to;
    }
    CHECK(state.clips[0].marks == std::vector<int>{40, 90});
    CHECK(stack.size() == 3);
    CHECK(stack.name(2) == "Move mark 30 to 40");
    // Another drag (another id) is its own step, and so is a move without an id.
    stack.push(make_move_mark(0, 40, 45, 8), state);
    stack.push(make_move_mark(0, 90, 95), state);
    stack.push(make_move_mark(0, 95, 99), state);
    CHECK(stack.size() == 6);
    stack.undo(state);
    stack.undo(state);
    stack.undo(state);
    CHECK(state.clips[0].marks == std::vector<int>{40, 90});
    stack.undo(state);
    CHECK(state.clips[0].marks == std::vector<int>{30, 90});

    SECTION("a drag does not merge into the saved state") {
        stack.redo(state);
        stack.mark_clean();
        stack.push(make_move_mark(0, 40, 41, 7), state);
        CHECK(stack.size() == 4);
        CHECK(stack.is_clean() == false);
        stack.undo(state);
        CHECK(stack.is_clean());
        CHECK(state.clips[0].marks == std::vector<int>{40, 90});
    }
    SECTION("slider drags of one parameter merge, of another do not") {
        SynthesisSettings s = state.synthesis;
        for (int n : {21, 22, 25}) {
            s.neighborhood = n;
            stack.push(make_set_synthesis(state, "neighborhood", s, 3), state);
        }
        s.overlap = 11;
        stack.push(make_set_synthesis(state, "overlap", s, 3), state);
        CHECK(stack.size() == 4);  // two marks, then one step per parameter
        CHECK(state.synthesis.neighborhood == 25);
        stack.undo(state);
        CHECK(state.synthesis.overlap == 20);
        stack.undo(state);
        CHECK(state.synthesis.neighborhood == 20);
    }
}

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
        const int x = source.column_of(root, ChannelType::Xposition), y = source.column_of(root, ChannelType::Yposition);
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

TEST_CASE("a project file round-trips the state, byte for byte", "[app-model][project]") {
    const std::string dir = scratch_dir("app-model-project");
    Editor editor;
    REQUIRE(editor.open_clip(mocap(kWalk)));
    REQUIRE(editor.add_mark(40));
    REQUIRE(editor.add_mark(200));
    REQUIRE(editor.set_trim(5, 400));
    REQUIRE(editor.set_parameter("method", "tile"));
    REQUIRE(editor.set_parameter("pca", "0.5,-1.25"));
    REQUIRE(editor.set_parameter("seed", "18446744073709551615"));
    const std::string path = dir + "/walk.motex.json";
    REQUIRE(editor.save_project(path));
    CHECK(editor.is_clean());

    const std::string text = read_bytes(path);
    // The clip is stored relative to the project file.
    CHECK(text.find("\"path\": \"../") != std::string::npos);
    CHECK(text.find("motion-viewer/07_05.bvh") != std::string::npos);

    Editor reopened;
    REQUIRE(reopened.open_project(path));
    CHECK(reopened.state() == editor.state());
    CHECK(reopened.state().synthesis.seed == 18446744073709551615ull);
    CHECK(reopened.state().synthesis.pca_coefficients == std::vector<double>{0.5, -1.25});
    CHECK(reopened.is_clean());
    CHECK_FALSE(reopened.history().can_undo());
    REQUIRE(reopened.save_project(dir + "/again.motex.json"));
    CHECK(read_bytes(dir + "/again.motex.json") == text);
}

TEST_CASE("bad project files are errors that name the file and what was expected", "[app-model][project][invalid]") {
    const std::string dir = scratch_dir("app-model-project-invalid");
    const std::string walk = mocap(kWalk);
    auto project_with = [&](const std::string& clip_fields, const std::string& extra = "") {
        return "{\"format\": \"motex-project\", \"version\": 1, \"clips\": [{\"path\": \"" + walk + "\"" + clip_fields + "}]" +
               extra + "}";
    };
    struct Case {
        std::string text, expected;
    };
    const Case cases[] = {
        {"{\"format\": \"motex-project\",\n  \"version\": 1,\n  \"clips\": [}", "bad.json:3:"},
        {"", "bad.json:1:"},
        {"[1, 2]", "expected a JSON object"},
        {"{\"format\": \"motex-project\", \"version\": 2, \"clips\": []}", "expected version to be a whole number between 1 and 1"},
        {"{\"format\": \"other\", \"version\": 1, \"clips\": []}", "expected \"format\": \"motex-project\""},
        {"{\"format\": \"motex-project\", \"version\": 1}", "expected a field \"clips\""},
        {project_with(", \"marks\": [30, 10]"), "expected clips[0].marks in ascending order"},
        {project_with(", \"marks\": \"30\""), "expected clips[0].marks to be an array"},
        {project_with(", \"marks\": [1.5]"), "expected clips[0].marks[0] to be a whole number"},
        {project_with(", \"trim\": [50, 10]"), "expected clips[0].trim first <= last"},
        {project_with("", ", \"current\": 3"), "expected current (a clip index)"},
        {project_with("", ", \"synthesis\": {\"method\": \"magic\"}"), "expected method pixel, patch, tile, pca or joint"},
        {project_with("", ", \"synthesis\": {\"overlap\": 0}"), "expected overlap between 1 and 2048"},
        {project_with(", \"marks\": [10, 600]"), "expected marks between 0 and 516, got 600"},
        {"{\"format\": \"motex-project\", \"version\": 1, \"clips\": [{\"path\": \"missing.bvh\"}]}", "missing.bvh"},
    };
    for (const Case& c : cases) {
        const std::string path = dir + "/bad.json";
        REQUIRE(write_file_atomic(path, c.text));
        Editor editor;
        REQUIRE(editor.open_clip(walk));
        const DocumentState before = editor.state();
        const Status opened = editor.open_project(path);
        INFO(c.text);
        REQUIRE_FALSE(opened);
        const std::string message = opened.error().to_string();
        INFO(message);
        CHECK(message.find("bad.json") != std::string::npos);
        CHECK(message.find(c.expected) != std::string::npos);
        CHECK(editor.state() == before);
    }
}

TEST_CASE("autosave writes at most every interval and goes away when saved", "[app-model][autosave]") {
    const std::string dir = scratch_dir("app-model-autosave");
    const std::string path = dir + "/state/autosave.motex.json";
    Autosave autosave(path, 5.0);
    DocumentState state = one_clip_state();
    state.clips[0].path = normalized_path(mocap(kWalk));
    state.clips[0].marks = {10};

    REQUIRE(autosave.update(state, 0, false, "", 0.0));  // revision 0: nothing edited yet
    CHECK(autosave.writes() == 0);
    REQUIRE(autosave.update(state, 1, false, "", 100.0));
    CHECK(autosave.writes() == 1);
    CHECK(std::filesystem::exists(path));
    state.clips[0].marks = {10, 20};
    REQUIRE(autosave.update(state, 2, false, "", 102.0));
    CHECK(autosave.writes() == 1);  // too soon
    REQUIRE(autosave.update(state, 2, false, "", 105.5));
    CHECK(autosave.writes() == 2);

    Result<std::optional<ProjectFile>> found = find_recovery(path);
    REQUIRE(found);
    REQUIRE(found->has_value());
    CHECK((*found)->state.clips[0].marks == std::vector<int>{10, 20});

    SECTION("a project saved after the autosave makes it stale") {
        const std::string project = dir + "/p.motex.json";
        REQUIRE(autosave.update(state, 3, false, project, 200.0));
        std::filesystem::last_write_time(path, std::filesystem::last_write_time(path) - std::chrono::seconds(10));
        REQUIRE(save_project(state, project));
        Result<std::optional<ProjectFile>> stale = find_recovery(path);
        REQUIRE(stale);
        CHECK_FALSE(stale->has_value());
    }
    SECTION("a clean state removes the autosave") {
        REQUIRE(autosave.update(state, 3, true, "", 106.0));
        CHECK_FALSE(std::filesystem::exists(path));
        Result<std::optional<ProjectFile>> none = find_recovery(path);
        REQUIRE(none);
        CHECK_FALSE(none->has_value());
    }
    SECTION("a broken autosave is an error, not a crash") {
        REQUIRE(write_file_atomic(path, "{\"format\": \"motex-project\", \"version\": 1, \"clips\": 4}"));
        Result<std::optional<ProjectFile>> broken = find_recovery(path);
        REQUIRE_FALSE(broken);
        CHECK(broken.error().to_string().find("autosave.motex.json") != std::string::npos);
    }
}

TEST_CASE("scripts run through the editor and stop at the first bad line", "[app-model][script]") {
    Editor editor;
    RecordingHost host;
    std::string log;
    const std::string walk = mocap(kWalk);

    SECTION("edits, undo and redo") {
        const Status ran = run_text(editor,
                                    "# a comment\n"
                                    "open \"" + walk + "\"\r\n"
                                    "add-mark 100\n\n"
                                    "add-mark 250\n"
                                    "move-mark 250 260\n"
                                    "undo\n"
                                    "assert-marks 100,250\n"
                                    "redo\n"
                                    "frame 42\n"
                                    "screenshot shot.png --frame 7\n"
                                    "set neighborhood 33\n"
                                    "assert-dirty\n"
                                    "assert-marks 100,260\n",
                                    log, host);
        INFO((ran ? "" : ran.error().to_string()));
        REQUIRE(ran);
        CHECK(editor.state().current_clip()->marks == std::vector<int>{100, 260});
        CHECK(editor.state().synthesis.neighborhood == 33);
        CHECK(host.frame == 42);
        CHECK(host.shots == std::vector<std::string>{"shot.png@7"});
        CHECK(host.lines == 12);
    }
    SECTION("errors name the script file and line") {
        struct Case {
            std::string line, expected;
        };
        const Case cases[] = {
            {"add-mark 900", "edit.script:2: error: add-mark: expected a frame between 0 and 516, got 900"},
            {"add-mark ten", "edit.script:2: error: add-mark: expected FRAME as a frame number, got 'ten'"},
            {"move-mark 5", "edit.script:2: error: move-mark: expected move-mark FROM TO"},
            {"assert-marks 1,2", "edit.script:2: error: assert-marks: expected marks 1,2, got none"},
            {"jump 4", "edit.script:2: error: expected a command ("},
            {"redo", "edit.script:2: error: redo: expected something to redo"},
            {"set pca 1,x", "edit.script:2: error: set: expected pca_coefficients as comma-separated"},
            {"frame 517", "edit.script:2: error: frame: expected a frame between 0 and 516, got 517"},
            {"open-project /no/such/p.motex.json", "edit.script:2: error: open-project: /no/such/p.motex.json"},
        };
        for (const Case& c : cases) {
            Editor fresh;
            const Status ran = run_text(fresh, "open \"" + walk + "\"\n" + c.line + "\nadd-mark 3\n", log, host);
            INFO(c.line);
            REQUIRE_FALSE(ran);
            CHECK(ran.error().to_string().find(c.expected) == 0);
            CHECK(fresh.state().current_clip()->marks.empty());  // line 3 never ran
        }
        const Result<std::vector<ScriptLine>> unterminated = parse_script("open \"x.bvh\nundo\n", "q.script");
        REQUIRE_FALSE(unterminated);
        CHECK(unterminated.error().to_string() == "q.script:1:6: error: expected a closing \"");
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
