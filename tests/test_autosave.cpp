// Autosave of the app's editing model (app/model/autosave): its interval and its removal on save.
#include <catch2/catch.hpp>
#include <filesystem>

#include "app/model/autosave.h"
#include "app/model/commands.h"
#include "app/model/editor.h"
#include "core/io/atomic_file.h"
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

}  // namespace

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
