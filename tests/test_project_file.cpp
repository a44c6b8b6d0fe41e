// Project files of the app's editing model (app/model/project_file): the round trip and the
// errors of bad files.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>
#include <string>

#include "app/model/editor.h"
#include "app/model/project_file.h"
#include "core/io/atomic_file.h"
#include "core/synth/settings.h"
#include "support.h"

using namespace motex;
using namespace motex::app;
using namespace motex::test;

namespace {

const std::string kWalk = "cmu-bvh/motion-viewer/07_05.bvh";  // 517 frames at 120 fps (+ a T-pose the editor drops)

std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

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
        return "{\"format\": \"motex-project\", \"version\": 1, \"clips\": [{\"path\": \"" + walk + "\"" + clip_fields +
               "}]" + extra + "}";
    };
    struct Case {
        std::string text, expected;
    };
    const Case cases[] = {
        {"{\"format\": \"motex-project\",\n  \"version\": 1,\n  \"clips\": [}", "bad.json:3:"},
        {"", "bad.json:1:"},
        {"[1, 2]", "expected a JSON object"},
        {"{\"format\": \"motex-project\", \"version\": 2, \"clips\": []}",
         "expected version to be a whole number between 1 and 1"},
        {"{\"format\": \"other\", \"version\": 1, \"clips\": []}", "expected \"format\": \"motex-project\""},
        {"{\"format\": \"motex-project\", \"version\": 1}", "expected a field \"clips\""},
        {project_with(", \"marks\": [30, 10]"), "expected clips[0].marks in ascending order"},
        {project_with(", \"marks\": \"30\""), "expected clips[0].marks to be an array"},
        {project_with(", \"marks\": [1.5]"), "expected clips[0].marks[0] to be a whole number"},
        {project_with(", \"trim\": [50, 10]"), "expected clips[0].trim first <= last"},
        {project_with("", ", \"current\": 3"), "expected current (a clip index)"},
        {project_with("", ", \"synthesis\": {\"method\": \"magic\"}"),
         "expected method " + range_text(*find_parameter("method"))},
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
