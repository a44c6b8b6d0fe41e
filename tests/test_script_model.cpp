// The script interpreter of the app's editing model (app/model/script) without a window: the
// commands run through the editor and the first bad line stops a script (tests/app/test_script
// runs scripts in the app).
#include <catch2/catch.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/model/editor.h"
#include "app/model/script.h"
#include "support.h"

using namespace motex;
using namespace motex::app;
using namespace motex::test;

namespace {

const std::string kWalk = "cmu-bvh/motion-viewer/07_05.bvh";  // 517 frames at 120 fps (+ a T-pose the editor drops)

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

TEST_CASE("scripts run through the editor and stop at the first bad line", "[app-model][script]") {
    Editor editor;
    RecordingHost host;
    std::string log;
    const std::string walk = mocap(kWalk);

    SECTION("edits, undo and redo") {
        const Status ran = run_text(editor,
                                    "# a comment\n"
                                    "open \"" +
                                        walk +
                                        "\"\r\n"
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
