// motex-cli's engine commands end to end on real walks: `synth` with every method (output,
// report, determinism, errors) and `analyze`.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "core/io/motion_file.h"
#include "support.h"

using namespace motex;
using namespace motex::test;

namespace {

const std::string kWalk = mocap("cmu-bvh/motion-viewer/07_05.bvh");

Motion load_or_fail(const std::string& path) {
    Result<Motion> m = load_motion(path);
    if (!m) FAIL(m.error().to_string());
    return std::move(*m);
}

nlohmann::json read_json(const std::string& path) {
    nlohmann::json json = nlohmann::json::parse(read_file(path), nullptr, false);
    if (json.is_discarded()) FAIL("not JSON: " + path);
    return json;
}

CommandResult synth(const std::string& arguments) { return run_cli("synth " + shell_quote(kWalk) + " " + arguments); }

}  // namespace

TEST_CASE("synth runs every method on 07_05 and writes the walk and a report") {
    const std::string dir = scratch_dir("cli-synth");
    for (const char* method : {"pixel", "patch", "tile", "pca", "joint"}) {
        DYNAMIC_SECTION(method) {
            const std::string out = dir + "/" + method + ".bvh", report = dir + "/" + method + ".json";
            const CommandResult r = synth(std::string("--method ") + method + " --frames 600 --seed 3 -o " +
                                          shell_quote(out) + " --report " + shell_quote(report));
            INFO(r.err);
            REQUIRE(r.exit_code == 0);
            const Motion m = load_or_fail(out);
            CHECK(m.frame_count() == 600);
            CHECK(m.frames.allFinite());
            const nlohmann::json json = read_json(report);
            CHECK(json["parameters"]["method"] == method);
            CHECK(json["parameters"]["seed"] == 3);
            CHECK(json["parameters"]["frames"] == 600);
            CHECK(json["output"]["frames"] == 600);
            CHECK(json["inputs"].size() == 1);
            CHECK(json["inputs"][0]["file"] == kWalk);
            CHECK(json["timings_ms"]["method_ms"].get<double>() > 0.0);
            const nlohmann::json& metrics = json["output"]["metrics"];
            CHECK(metrics.is_object());
            CHECK(metrics.dump().find("foot") != std::string::npos);
            CHECK(metrics.dump().find("jerk") != std::string::npos);
            CHECK(metrics.dump().find("coverage") != std::string::npos);
        }
    }
}

TEST_CASE("synth is deterministic for a seed and differs for another") {
    const std::string dir = scratch_dir("cli-synth-seed");
    const auto run = [&](const std::string& name, int seed) {
        const CommandResult r = synth("--method patch --frames 500 --seed " + std::to_string(seed) + " -o " +
                                      shell_quote(dir + "/" + name));
        INFO(r.err);
        REQUIRE(r.exit_code == 0);
        return read_file(dir + "/" + name);
    };
    const std::string a = run("a.bvh", 5), b = run("b.bvh", 5), c = run("c.bvh", 6);
    CHECK(a == b);
    CHECK(a != c);
}

TEST_CASE("synth --cleanup reports foot skate before and after, never worse") {
    const std::string dir = scratch_dir("cli-synth-cleanup");
    const CommandResult r = synth("--method pixel --frames 600 --cleanup -o " + shell_quote(dir + "/out.glb") +
                                  " --report " + shell_quote(dir + "/report.json"));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const nlohmann::json json = read_json(dir + "/report.json");
    REQUIRE(json.contains("cleanup"));
    CHECK(json["cleanup"]["after"]["foot_skate_ratio"].get<double>() <=
          json["cleanup"]["before"]["foot_skate_ratio"].get<double>());
    // glTF keys are times: sampled back at the clip's 120 fps they are the 600 frames.
    LoadOptions at_120;
    at_120.fps = 120.0;
    Result<Motion> glb = load_motion(dir + "/out.glb", at_120);
    REQUIRE(glb.ok());
    CHECK(glb->frame_count() == 600);
}

TEST_CASE("synth takes several clips of one skeleton and manual stride boundaries") {
    const std::string asf = mocap("cmu-amc/mocapPlayer/07-walk.asf");
    const std::string a = mocap("cmu-amc/mocapPlayer/07_01-walk.amc"), b = mocap("cmu-amc/mocapPlayer/07_02-walk.amc");
    const std::string out = scratch_dir("cli-synth-clips") + "/tile.bvh";
    const CommandResult r = run_cli("synth " + shell_quote(a) + " " + shell_quote(b) + " --asf " + shell_quote(asf) +
                                    " --method tile --seconds 10 -o " + shell_quote(out));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(load_or_fail(out).frame_count() == 1200);  // 10 s at 120 fps

    const std::string manual = scratch_dir("cli-synth-manual") + "/tile.bvh";
    const CommandResult m =
        synth("--method tile --frames 400 --boundaries 40,170,300,430 --strides 0,2,1 -o " + shell_quote(manual));
    INFO(m.err);
    REQUIRE(m.exit_code == 0);
    CHECK(load_or_fail(manual).frame_count() == 400);
}

TEST_CASE("synth refuses bad parameters with exit code 2 and names the problem") {
    const std::string out = scratch_dir("cli-synth-bad") + "/never.bvh";
    const auto bad = [&](const std::string& arguments, const std::string& expected) {
        const CommandResult r = synth(arguments + " -o " + shell_quote(out));
        INFO(arguments << "\n" << r.err);
        CHECK(r.exit_code == 2);
        CHECK(r.err.find(expected) != std::string::npos);
    };
    bad("--method texture", "--method");
    bad("--weighting nearest", "--weighting");
    bad("--frames 0", "--frames");
    bad("--pca-coeffs 1,x", "--pca-coeffs");
    bad("--boundaries 10,20 --boundaries 30,40", "one --boundaries list per clip");
    bad("--boundaries 10,99999", "--boundaries");
    bad("--strides 0,x", "--strides");
    CHECK(run_cli("synth /nonexistent.bvh -o " + shell_quote(out)).exit_code == 1);
    // A method that cannot work on the input is bad input, not a crash.
    const CommandResult r = synth("--method pixel --neighborhood 999 -o " + shell_quote(out));
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("neighborhood") != std::string::npos);
}

TEST_CASE("analyze finds the strides of a real walk and agrees with the cycle period") {
    const std::string bandai = mocap("bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh");
    const CommandResult r = run_cli("analyze " + shell_quote(kWalk) + " " + shell_quote(bandai) + " --json");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const nlohmann::json all = nlohmann::json::parse(r.out, nullptr, false);
    REQUIRE(all.is_array());
    REQUIRE(all.size() == 2);
    for (const nlohmann::json& a : all) {
        INFO(a["file"]);
        const nlohmann::json& strides = a["strides"];
        CHECK(strides["count"].get<int>() >= 2);
        CHECK(strides["period_agreement"].get<double>() < 0.1);
        CHECK(a["correlation"]["top_pairs"].size() == 5);
        CHECK(a["metrics"].is_object());
    }
    CHECK(all[1]["strides"]["count"].get<int>() >= 6);  // the long Bandai walk

    const CommandResult text = run_cli("analyze " + shell_quote(kWalk));
    REQUIRE(text.exit_code == 0);
    CHECK(text.out.find("strides") != std::string::npos);
    CHECK(text.out.find("foot skate") != std::string::npos);
}

TEST_CASE("synth shows its progress on a terminal, and none when stderr is not one") {
    // joint at 2400 frames runs for about a second: long enough for the progress line (0.3 s).
    const std::string dir = scratch_dir("cli-synth-progress");
    const std::string arguments = "--method joint --frames 2400 -o " + shell_quote(dir + "/walk.bvh");

    const CommandResult captured = synth(arguments);
    REQUIRE(captured.exit_code == 0);
    CHECK(captured.err.find('%') == std::string::npos);
    CHECK(captured.err.find('\r') == std::string::npos);

    // script(1) gives the command a terminal and records what it wrote there.
    const std::string command = shell_quote(MOTEX_CLI_PATH) + " synth " + shell_quote(kWalk) + " " + arguments;
    const CommandResult on_terminal =
        run_command("script -qec " + shell_quote(command) + " " + shell_quote(dir + "/terminal.txt"));
    REQUIRE(on_terminal.exit_code == 0);
    const std::string transcript = read_file(dir + "/terminal.txt");
    INFO(transcript);
    CHECK(transcript.find("synthesizing") != std::string::npos);
    CHECK(transcript.find('%') != std::string::npos);
    CHECK(transcript.find("wrote ") != std::string::npos);
}
