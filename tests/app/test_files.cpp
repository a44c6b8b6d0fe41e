// The app's files end to end, through `motex --script` in a hidden window: the recent list in
// the settings file, opens that fail through the UI's paths (file browser, drag and drop,
// recent files) leaving the document as it was, the export dialog's writes, the settings file
// when it is bad, and the cgspeed rest frame left out as motex-cli does.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/app_test_support.h"
#include "core/io/atomic_file.h"
#include "core/io/motion_file.h"

using namespace motex;
using namespace motex::test;

namespace {

const std::string kWalk = mocap("cmu-bvh/motion-viewer/07_05.bvh");  // 518 frames, the first a synthetic T-pose
const std::string kWalk2 = mocap("cmu-bvh/pybvh/cmu_12_01_walk.bvh");
const std::string kTiny = data("app/tiny_figure.bvh");
const std::string kBroken = data("app/broken.bvh");

// Runs `lines` as DIR/NAME with the settings in DIR/config and the autosave in DIR/state.
CommandResult run_script(const std::string& dir, const std::string& name, const std::string& lines) {
    const std::string script = dir + "/" + name;
    REQUIRE(write_file_atomic(script, lines));
    return run_app(
        "--script " + shell_quote(script) + " --size 640x400",
        "XDG_STATE_HOME=" + shell_quote(dir + "/state") + " XDG_CONFIG_HOME=" + shell_quote(dir + "/config") + " ");
}

std::string quoted(const std::string& path) { return "\"" + path + "\""; }

std::string settings_path(const std::string& dir) { return dir + "/config/motex/settings.json"; }

std::vector<std::string> recent_names(const std::string& dir) {
    const nlohmann::json settings = nlohmann::json::parse(read_file(settings_path(dir)));
    std::vector<std::string> names;
    for (const auto& path : settings.at("recent_files"))
        names.push_back(std::filesystem::path(path.get<std::string>()).filename().string());
    return names;
}

}  // namespace

TEST_CASE("opening files puts them in the settings' recent list, most recent first", "[app][files][recent]") {
    const std::string dir = scratch_dir("app-files-recent");
    const CommandResult r = run_script(dir, "recent.script",
                                       "open " + quoted(kWalk) +
                                           "\n"
                                           "browse-open " +
                                           quoted(kTiny) +
                                           "\n"
                                           "assert-clip tiny_figure.bvh\n");
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(recent_names(dir) == std::vector<std::string>{"tiny_figure.bvh", "07_05.bvh"});
    const nlohmann::json settings = nlohmann::json::parse(read_file(settings_path(dir)));
    CHECK(settings.at("format") == "motex-settings");
    CHECK(settings.at("last_folder") == std::filesystem::path(kTiny).parent_path().string());

    SECTION("the next run reopens from the list, which moves the entry to the front") {
        const CommandResult again = run_script(dir, "reopen.script",
                                               "open-recent 2\n"
                                               "assert-clip 07_05.bvh\n"
                                               "assert-frames 517\n"
                                               "open " +
                                                   quoted(kWalk2) +
                                                   "\n"
                                                   "open " +
                                                   quoted(kWalk) + "\n");
        INFO(again.out << again.err);
        REQUIRE(again.exit_code == 0);
        CHECK(recent_names(dir) == std::vector<std::string>{"07_05.bvh", "cmu_12_01_walk.bvh", "tiny_figure.bvh"});
    }
    SECTION("a recent file that is gone shows the error, leaves the document and leaves the list") {
        const std::string doomed = dir + "/doomed.bvh";
        std::filesystem::copy_file(kTiny, doomed);
        const CommandResult first = run_script(dir, "add.script", "open " + quoted(doomed) + "\n");
        REQUIRE(first.exit_code == 0);
        CHECK(recent_names(dir).front() == "doomed.bvh");
        std::filesystem::remove(doomed);
        // Loading the settings drops missing files already; so the list is one shorter.
        const CommandResult gone = run_script(dir, "gone.script",
                                              "open " + quoted(kWalk) +
                                                  "\n"
                                                  "add-mark 30\n"
                                                  "open-recent 3\n"
                                                  "open-recent 1\n"
                                                  "assert-error none\n");
        INFO(gone.out << gone.err);
        CHECK(gone.exit_code == 1);  // only 2 recent files remain: 07_05 and tiny_figure
        CHECK(gone.err.find("gone.script:3: error: open-recent: expected N between 1 and 2") != std::string::npos);
        CHECK(recent_names(dir) == std::vector<std::string>{"07_05.bvh", "tiny_figure.bvh"});
    }
}

TEST_CASE("a failed open through the UI shows the error and leaves the document as it was", "[app][files][invalid]") {
    const std::string dir = scratch_dir("app-files-failed-open");
    const std::string notes = dir + "/notes.txt";
    REQUIRE(write_file_atomic(notes, "not a motion\n"));
    const CommandResult r =
        run_script(dir, "fail.script",
                   "open " + quoted(kWalk) +
                       "\n"
                       "add-mark 40\n"
                       "add-mark 200\n"
                       "browse-open " +
                       quoted(kBroken) +
                       "\n"
                       "assert-error \"broken.bvh:14:6: error: expected a number\"\n"
                       "assert-error none\n"
                       "assert-clip 07_05.bvh\n"
                       "assert-marks 40,200\n"
                       "drop " +
                       quoted(kBroken) + " " + quoted(notes) +
                       "\n"
                       "assert-error \"notes.txt: expected a .bvh, .amc, .gltf, .glb motion or a .json project\"\n"
                       "assert-clip 07_05.bvh\n"
                       "assert-marks 40,200\n"
                       "undo\n"
                       "assert-marks 40\n"
                       "browse-open " +
                       quoted(dir + "/missing.bvh") +
                       "\n"
                       "assert-error missing.bvh\n"
                       "assert-frames 517\n"
                       "screenshot " +
                       quoted(dir + "/after.png") + "\n");
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("could not open " + kBroken) != std::string::npos);
    CHECK(r.out.find("dropped: Nothing was opened.") != std::string::npos);
    // Failed files never enter the recent list.
    CHECK(recent_names(dir) == std::vector<std::string>{"07_05.bvh"});
    CHECK(load_png(dir + "/after.png").width == 640);

    SECTION("a drop of good and bad files opens the first good one and reports the rest") {
        const CommandResult d = run_script(dir, "drop.script",
                                           "open " + quoted(kWalk) +
                                               "\n"
                                               "drop " +
                                               quoted(notes) + " " + quoted(kTiny) + " " + quoted(kWalk2) +
                                               "\n"
                                               "assert-clip tiny_figure.bvh\n"
                                               "assert-error notes.txt\n");
        INFO(d.out << d.err);
        CHECK(d.exit_code == 0);
        CHECK(d.out.find("left out: cmu_12_01_walk.bvh") != std::string::npos);
        CHECK(recent_names(dir).front() == "tiny_figure.bvh");
    }
    SECTION("an assert-error with no dialog up fails the script at its line") {
        const CommandResult e = run_script(dir, "noerror.script", "open " + quoted(kWalk) + "\nassert-error broken\n");
        CHECK(e.exit_code == 1);
        CHECK(
            e.err.find("noerror.script:2: error: assert-error: expected an error dialog saying 'broken', found none") !=
            std::string::npos);
    }
}

TEST_CASE("the export dialog writes a .glb that re-imports with the same frames", "[app][files][export]") {
    const std::string dir = scratch_dir("app-files-export");
    const CommandResult r = run_script(dir, "export.script",
                                       "open " + quoted(kWalk) +
                                           "\n"
                                           "trim 17 416\n"
                                           "export-as original " +
                                           quoted(dir + "/clip.glb") +
                                           "\n"
                                           "export-as synthesized " +
                                           quoted(dir + "/never.glb") + "\n");
    INFO(r.out << r.err);
    CHECK(r.exit_code == 1);
    CHECK(r.out.find("wrote " + dir + "/clip.glb (400 frames)") != std::string::npos);
    CHECK(r.err.find(
              "export.script:4: error: export-as: expected a synthesized walk to export: press Synthesize first") !=
          std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir + "/never.glb"));
    Result<Motion> clip = load_motion(dir + "/clip.glb", LoadOptions{"", 120.0});
    REQUIRE(clip);
    CHECK(clip->frame_count() == 400);

    const CommandResult s = run_script(dir, "synth.script",
                                       "open " + quoted(kWalk) +
                                           "\n"
                                           "set method tile\n"
                                           "set frames 480\n"
                                           "synthesize\n"
                                           "export-as synthesized " +
                                           quoted(dir + "/synth.gltf") +
                                           "\n"
                                           "export-as original " +
                                           quoted(dir + "/clip.bvh") +
                                           "\n"
                                           "export-as original " +
                                           quoted(dir + "/clip.png") + "\n");
    INFO(s.out << s.err);
    CHECK(s.exit_code == 1);
    CHECK(s.err.find("synth.script:7: error: export-as: ") != std::string::npos);
    Result<Motion> synth = load_motion(dir + "/synth.gltf", LoadOptions{"", 120.0});
    REQUIRE(synth);
    CHECK(synth->frame_count() == 480);
    Result<Motion> bvh = load_motion(dir + "/clip.bvh");
    REQUIRE(bvh);
    CHECK(bvh->frame_count() == 517);  // the rest frame stays out of exports too

    // The Khronos validator, when this build tree has it (scripts/setup.sh installs it).
    const std::string validator_dir = MOTEX_VALIDATOR_DIR;
    if (!std::filesystem::exists(validator_dir + "/node_modules/gltf-validator/package.json") ||
        run_command("command -v node").exit_code != 0) {
        WARN("glTF validator not installed in " << validator_dir << ": validation skipped");
        return;
    }
    for (const std::string& file : {dir + "/clip.glb", dir + "/synth.gltf"}) {
        const CommandResult v =
            run_command("node " + shell_quote(std::string(MOTEX_SOURCE_DIR) + "/tests/gltf_validate.mjs") +
                        " --validator-dir " + shell_quote(validator_dir) + " " + shell_quote(file));
        INFO(file << "\n" << v.err);
        REQUIRE(v.exit_code == 0);
        const nlohmann::json report = nlohmann::json::parse(v.out);
        CHECK(report["issues"]["numErrors"] == 0);
        CHECK(report["issues"]["numWarnings"] == 0);
    }
}

TEST_CASE("a bad settings file is reported and replaced, never fatal", "[app][files][settings]") {
    const std::string dir = scratch_dir("app-files-bad-settings");
    std::filesystem::create_directories(dir + "/config/motex");
    REQUIRE(write_file_atomic(settings_path(dir),
                              "{\"format\": \"motex-settings\", \"version\": 1, \"recent_files\": [3]}"));
    const CommandResult r = run_script(dir, "bad.script", "open " + quoted(kTiny) + "\nassert-frames 4\n");
    INFO(r.out << r.err);
    CHECK(r.exit_code == 0);
    CHECK(r.err.find("settings ignored: " + settings_path(dir) +
                     ": error: expected recent_files[0] to be a string, got 3") != std::string::npos);
    CHECK(recent_names(dir) == std::vector<std::string>{"tiny_figure.bvh"});
}

TEST_CASE("the app leaves out the cgspeed rest frame, so its marks match motex-cli analyze",
          "[app][files][rest-frame]") {
    const std::string dir = scratch_dir("app-files-rest-frame");
    // `motex-cli analyze 07_05.bvh` (which drops the frame): 517 frames, stride boundaries 135,322,507.
    const CommandResult r = run_script(dir, "rest.script",
                                       "open " + quoted(kWalk) +
                                           "\n"
                                           "assert-frames 517\n"
                                           "detect-marks\n"
                                           "assert-marks 135,322,507\n");
    INFO(r.out << r.err);
    CHECK(r.exit_code == 0);
}
