// motex --script end to end: UI commands run through the app's own editor in a hidden window;
// project files, undo, autosave recovery and export checked on what lands on disk.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/app_test_support.h"
#include "core/io/atomic_file.h"
#include "core/io/motion_file.h"
#include "core/root_motion.h"

using namespace motex;
using namespace motex::test;

namespace {

// 518 frames at 120 fps in the file; the app leaves out the first (a synthetic T-pose): 517.
const std::string kWalk = mocap("cmu-bvh/motion-viewer/07_05.bvh");

// Writes `lines` to DIR/NAME and runs it; the autosave lives in DIR/state, the settings
// (recent files) in DIR/config.
CommandResult run_script(const std::string& dir, const std::string& name, const std::string& lines,
                         const std::string& flags = "") {
    const std::string script = dir + "/" + name;
    REQUIRE(write_file_atomic(script, lines));
    return run_app(
        "--script " + shell_quote(script) + " --size 640x400 " + flags,
        "XDG_STATE_HOME=" + shell_quote(dir + "/state") + " XDG_CONFIG_HOME=" + shell_quote(dir + "/config") + " ");
}

// A path as a script word (the script reader takes double quotes, not the shell's).
std::string quoted(const std::string& path) { return "\"" + path + "\""; }

std::vector<int> project_marks(const std::string& path) {
    const nlohmann::json project = nlohmann::json::parse(read_file(path));
    return project.at("clips").at(0).at("marks").get<std::vector<int>>();
}

// The stride ruler's mark colour (app/stride_ruler.cpp), in the timeline strip at the bottom.
int ruler_mark_pixels(const RgbImage& image) {
    int count = 0;
    for (int y = image.height - kTimelineHeight; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const auto p = image.at(x, y);
            count += (std::abs(p[0] - 120) < 12 && std::abs(p[1] - 215) < 12 && std::abs(p[2] - 250) < 12) ? 1 : 0;
        }
    return count;
}

}  // namespace

TEST_CASE("a scripted session saves a project that re-opens with the same marks", "[app][script]") {
    const std::string dir = scratch_dir("app-script-project");
    const std::string project = dir + "/walk.motex.json";
    const CommandResult r = run_script(dir, "edit.script",
                                       "open " + quoted(kWalk) +
                                           "\n"
                                           "add-mark 100\n"
                                           "add-mark 250\n"
                                           "add-mark 400\n"
                                           "move-mark 250 260\n"
                                           "undo\n"
                                           "assert-marks 100,250,400\n"
                                           "redo\n"
                                           "assert-marks 100,260,400\n"
                                           "save-project " +
                                           quoted(project) +
                                           "\n"
                                           "assert-clean\n");
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("ran 11 line(s)") != std::string::npos);
    CHECK(project_marks(project) == std::vector<int>{100, 260, 400});

    const CommandResult again = run_script(dir, "check.script",
                                           "open-project " + quoted(project) +
                                               "\n"
                                               "assert-marks 100,260,400\n"
                                               "assert-clean\n"
                                               "remove-mark 100\n"
                                               "assert-marks 260,400\n"
                                               "assert-dirty\n");
    INFO(again.out << again.err);
    CHECK(again.exit_code == 0);
    // The project given on the command line works the same way.
    const CommandResult direct = run_script(dir, "direct.script", "assert-marks 100,260,400\n", shell_quote(project));
    INFO(direct.out << direct.err);
    CHECK(direct.exit_code == 0);
}

TEST_CASE("an edit then its undo saves a project byte for byte equal to the one before", "[app][script][undo]") {
    const std::string dir = scratch_dir("app-script-undo");
    const CommandResult r = run_script(dir, "undo.script",
                                       "open " + quoted(kWalk) +
                                           "\n"
                                           "add-mark 50\n"
                                           "set method tile\n"
                                           "save-project " +
                                           quoted(dir + "/before.motex.json") +
                                           "\n"
                                           "add-mark 80\n"
                                           "move-mark 50 60\n"
                                           "set neighborhood 40\n"
                                           "trim 10 300\n"
                                           "in-place on\n"
                                           "detect-marks\n"
                                           "save-project " +
                                           quoted(dir + "/edited.motex.json") +
                                           "\n"
                                           "undo\nundo\nundo\nundo\nundo\nundo\n"
                                           "save-project " +
                                           quoted(dir + "/after.motex.json") + "\n",
                                       "");
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    const std::string before = read_file(dir + "/before.motex.json");
    const std::string edited = read_file(dir + "/edited.motex.json");
    const std::string after = read_file(dir + "/after.motex.json");
    REQUIRE(!before.empty());
    CHECK(after == before);
    CHECK(edited != before);
    CHECK(edited.find("\"in_place\": true") != std::string::npos);
    CHECK(edited.find("\"neighborhood\": 40") != std::string::npos);
}

TEST_CASE("the ruler shows the stride marks in a scripted screenshot", "[app][script][screenshot]") {
    const std::string dir = scratch_dir("app-script-ruler");
    const CommandResult r = run_script(dir, "ruler.script",
                                       "open " + quoted(kWalk) +
                                           "\n"
                                           "screenshot " +
                                           quoted(dir + "/plain.png") +
                                           "\n"
                                           "detect-marks\n"
                                           "screenshot " +
                                           quoted(dir + "/marked.png") + " --frame 200\n");
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    const RgbImage plain = load_png(dir + "/plain.png"), marked = load_png(dir + "/marked.png");
    REQUIRE(plain.width == 640);
    REQUIRE(marked.height == 400);
    CHECK(ruler_mark_pixels(plain) == 0);
    // Three detected marks (135, 322, 507 as motex-cli analyze), each a line across the 20 px
    // ruler (measured: 66 pixels at 640x400).
    CHECK(ruler_mark_pixels(marked) >= 3 * 20);
}

// The synthesized walk's green bones (app/viewport_panel.h), anywhere in the picture.
int preview_pixels(const RgbImage& image) {
    int count = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::array<int, 3> p = image.at(x, y);
            if (p[1] >= 90 && p[1] >= p[0] + 50 && p[1] >= p[2] + 30) ++count;
        }
    return count;
}

TEST_CASE("a scripted synthesis shows the new walk beside the clip and exports it", "[app][script][synthesis]") {
    const std::string dir = scratch_dir("app-script-synthesis");
    const CommandResult r = run_script(dir, "synth.script",
                                       "open " + quoted(kWalk) +
                                           "\n"
                                           "screenshot " +
                                           quoted(dir + "/before.png") +
                                           " --frame 100\n"
                                           "set method tile\n"
                                           "set frames 600\n"
                                           "set seed 7\n"
                                           "synthesize\n"
                                           "screenshot " +
                                           quoted(dir + "/after.png") +
                                           " --frame 100\n"
                                           "export-synthesis " +
                                           quoted(dir + "/tile.bvh") +
                                           "\n"
                                           "undo\n"
                                           "assert-dirty\n");
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("synthesized 600 frames (tile)") != std::string::npos);
    CHECK(preview_pixels(load_png(dir + "/before.png")) == 0);
    CHECK(preview_pixels(load_png(dir + "/after.png")) > 200);
    Result<Motion> exported = load_motion(dir + "/tile.bvh");
    REQUIRE(exported.ok());
    CHECK(exported->frame_count() == 600);
    // Nothing synthesized yet: export-synthesis refuses with the line number.
    const CommandResult none = run_script(
        dir, "none.script", "open " + quoted(kWalk) + "\nexport-synthesis " + quoted(dir + "/never.bvh") + "\n");
    CHECK(none.exit_code == 1);
    CHECK(none.err.find("none.script:2") != std::string::npos);
}

// The Synthesis window's progress bar fill (ImGui's dark style, PlotHistogram: 0.90, 0.70, 0)
// inside the window's place at the top left.
int progress_bar_pixels(const RgbImage& image) {
    int count = 0;
    for (int y = 0; y < std::min(image.height, 420); ++y)
        for (int x = 0; x < std::min(image.width, 330); ++x) {
            const auto p = image.at(x, y);
            count += (std::abs(p[0] - 230) < 8 && std::abs(p[1] - 179) < 8 && p[2] < 8) ? 1 : 0;
        }
    return count;
}

TEST_CASE("a long synthesis shows a progress bar in the Synthesis window, and Cancel ends it",
          "[app][script][synthesis]") {
    const std::string dir = scratch_dir("app-script-progress");
    const std::string script = dir + "/progress.script";
    // pixel at the longest output runs for about a minute: the bar shows after 0.3 s.
    REQUIRE(write_file_atomic(script, "open " + quoted(kWalk) + "\n" +
                                          "set method pixel\n"
                                          "set frames 200000\n"
                                          "start-synthesis\n"
                                          "wait-progress 0.15\n"
                                          "screenshot " +
                                          quoted(dir + "/running.png") + "\n" +
                                          "cancel-synthesis\n"
                                          "screenshot " +
                                          quoted(dir + "/cancelled.png") + "\n"));
    const CommandResult r = run_app(
        "--script " + shell_quote(script) + " --size 1280x720",
        "XDG_STATE_HOME=" + shell_quote(dir + "/state") + " XDG_CONFIG_HOME=" + shell_quote(dir + "/config") + " ");
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("started a synthesis (pixel)") != std::string::npos);
    const int running = progress_bar_pixels(load_png(dir + "/running.png"));
    const int cancelled = progress_bar_pixels(load_png(dir + "/cancelled.png"));
    WARN("progress bar fill: " << running << " pixels while running, " << cancelled << " after Cancel");
    CHECK(running > 100);
    CHECK(cancelled < 10);
    // Nothing running: the wait refuses with the line number.
    const CommandResult idle = run_script(dir, "idle.script", "open " + quoted(kWalk) + "\nwait-progress 0.5\n");
    CHECK(idle.exit_code == 1);
    CHECK(idle.err.find("idle.script:2") != std::string::npos);
}

TEST_CASE("autosave lets the next start recover the edits of a killed session", "[app][script][autosave]") {
    const std::string dir = scratch_dir("app-script-autosave");
    const std::string autosave = dir + "/state/motex/autosave.motex.json";
    const CommandResult killed = run_script(dir, "crash.script",
                                            "open " + quoted(kWalk) +
                                                "\n"
                                                "add-mark 120\n"
                                                "add-mark 240\n"
                                                "trim 20 500\n"
                                                "crash\n"
                                                "add-mark 360\n",
                                            "--autosave-interval 0");
    INFO(killed.out << killed.err);
    CHECK(killed.exit_code != 0);
    REQUIRE(std::filesystem::exists(autosave));
    CHECK(project_marks(autosave) == std::vector<int>{120, 240});

    SECTION("--recover restores the marks and trim, unsaved; a clean exit removes the autosave") {
        const CommandResult recovered = run_script(dir, "recover.script",
                                                   "assert-marks 120,240\n"
                                                   "assert-dirty\n"
                                                   "export " +
                                                       quoted(dir + "/recovered.bvh") + "\n",
                                                   "--recover");
        INFO(recovered.out << recovered.err);
        CHECK(recovered.exit_code == 0);
        CHECK(recovered.out.find("recovered 1 clip(s)") != std::string::npos);
        CHECK(recovered.out.find("(481 frames)") != std::string::npos);
        CHECK_FALSE(std::filesystem::exists(autosave));
    }
    SECTION("without --recover the script starts empty") {
        const CommandResult fresh = run_script(dir, "fresh.script", "assert-marks none\n");
        INFO(fresh.out << fresh.err);
        CHECK(fresh.exit_code == 0);
        // It was not this session's to remove: the next start can still recover it.
        CHECK(std::filesystem::exists(autosave));
    }
}

TEST_CASE("an exported trimmed clip re-imports with core's loader", "[app][script][export]") {
    const std::string dir = scratch_dir("app-script-export");
    const CommandResult r = run_script(dir, "export.script",
                                       "open " + quoted(kWalk) +
                                           "\n"
                                           "trim 10 100\n"
                                           "export " +
                                           quoted(dir + "/trimmed.bvh") +
                                           "\n"
                                           "in-place on\n"
                                           "export " +
                                           quoted(dir + "/in_place.bvh") +
                                           "\n"
                                           "export " +
                                           quoted(dir + "/in_place.glb") + "\n");
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    LoadOptions as_the_app;
    as_the_app.drop_synthetic_rest_frame = true;
    Result<Motion> source = load_motion(kWalk, as_the_app);
    Result<Motion> trimmed = load_motion(dir + "/trimmed.bvh");
    Result<Motion> in_place = load_motion(dir + "/in_place.bvh");
    REQUIRE(source);
    REQUIRE(trimmed);
    REQUIRE(in_place);
    CHECK(trimmed->frame_count() == 91);
    CHECK(in_place->frame_count() == 91);
    CHECK(trimmed->fps == Approx(120.0));
    // Its first frame is the source's frame 10 (to the BVH writer's rounding).
    for (int c = 0; c < source->channel_count(); ++c)
        CHECK(trimmed->frames(0, c) == Approx(source->frames(10, c)).margin(1e-3));
    const int root = root_motion_joint(*in_place);
    const int x = in_place->column_of(root, ChannelType::Xposition);
    const int z = in_place->column_of(root, ChannelType::Zposition);
    CHECK(trimmed->frames.col(x).maxCoeff() - trimmed->frames.col(x).minCoeff() > 1.0);  // the walk travels
    CHECK(in_place->frames.col(x).maxCoeff() - in_place->frames.col(x).minCoeff() == Approx(0.0).margin(1e-6));
    CHECK(in_place->frames.col(z).maxCoeff() - in_place->frames.col(z).minCoeff() == Approx(0.0).margin(1e-6));
    Result<Motion> glb = load_motion(dir + "/in_place.glb", LoadOptions{"", 120.0});
    REQUIRE(glb);
    CHECK(glb->frame_count() == 91);
}

TEST_CASE("bad scripts and bad project files exit 1 naming the file and line", "[app][script][invalid]") {
    const std::string dir = scratch_dir("app-script-invalid");
    SECTION("a project file that is not a motex project") {
        const std::string bad = dir + "/broken.motex.json";
        REQUIRE(
            write_file_atomic(bad, "{\"format\": \"motex-project\", \"version\": 1,\n \"clips\": [{\"path\": 7}]}\n"));
        const CommandResult r = run_script(dir, "bad.script", "add-mark 1\n", "");
        CHECK(r.exit_code == 1);
        const CommandResult p = run_script(dir, "open.script", "\nopen-project " + quoted(bad) + "\n");
        INFO(p.out << p.err);
        CHECK(p.exit_code == 1);
        CHECK(p.err.find("open.script:2: error: open-project: ") != std::string::npos);
        CHECK(p.err.find("broken.motex.json: error: expected clips[0].path to be a string, got 7") !=
              std::string::npos);
        const CommandResult shot = run_app("--screenshot " + shell_quote(dir + "/never.png") + " " + shell_quote(bad));
        CHECK(shot.exit_code == 1);
        CHECK(shot.err.find("broken.motex.json") != std::string::npos);
        CHECK_FALSE(std::filesystem::exists(dir + "/never.png"));
    }
    SECTION("malformed JSON names the line") {
        const std::string bad = dir + "/torn.motex.json";
        REQUIRE(write_file_atomic(bad, "{\"format\": \"motex-project\",\n \"version\": 1,\n \"clips\": [\n"));
        const CommandResult r = run_script(dir, "torn.script", "open-project " + quoted(bad) + "\n");
        CHECK(r.exit_code == 1);
        CHECK(r.err.find("torn.motex.json:4:") != std::string::npos);
    }
    SECTION("a failed assertion stops the script at its line") {
        const CommandResult r = run_script(dir, "assert.script",
                                           "open " + quoted(kWalk) + "\nadd-mark 5\nassert-marks 5,6\nsave-project " +
                                               quoted(dir + "/never.motex.json") + "\n");
        CHECK(r.exit_code == 1);
        CHECK(r.err.find("assert.script:3: error: assert-marks: expected marks 5,6, got 5") != std::string::npos);
        CHECK_FALSE(std::filesystem::exists(dir + "/never.motex.json"));
    }
    SECTION("a missing script") {
        const CommandResult r = run_app("--script " + shell_quote(dir + "/no-such.script"));
        CHECK(r.exit_code == 1);
        CHECK(r.err.find("no-such.script") != std::string::npos);
    }
}

TEST_CASE("motex --help lists the script's commands, and an unknown one's error names them all",
          "[app][script][help]") {
    const CommandResult help = run_app("--help");
    INFO(help.out << help.err);
    CHECK(help.exit_code == 0);
    CHECK(help.out.find("motex --script SCRIPT") != std::string::npos);
    for (const char* line :
         {"\n  move-mark FROM TO  ", "\n  screenshot PATH [--frame N]  ", "\n  set PARAM VALUE  ",
          "\n  assert-marks F1,F2,...  ", "\n  detect-marks  ", "\n  set-view trails|contacts|stride-marks on|off\n"})
        CHECK(help.out.find(line) != std::string::npos);
    CHECK(help.out.find("pca_coefficients") != std::string::npos);  // set's parameters, from core's table

    const std::string dir = scratch_dir("app-script-help");
    const CommandResult r = run_script(dir, "jump.script", "\njump 4\n");
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("jump.script:2: error: expected a command (add-mark, assert-clean, assert-clip, assert-dirty, ") !=
          std::string::npos);
    CHECK(r.err.find(", set, set-view, start-synthesis, synthesize, trim, undo, wait-progress), got 'jump'") !=
          std::string::npos);
}
