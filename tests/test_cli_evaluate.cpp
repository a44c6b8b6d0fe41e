// `motex-cli evaluate` end to end on real walks: the single-example figures as text and JSON,
// inter diversity over several outputs, the evaluation rate, the synthesis report's copy of
// them, and errors that name the file.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "support.h"

using namespace motex::test;

namespace {

const std::string kWalk = mocap("cmu-bvh/motion-viewer/07_05.bvh");
const std::string kBandai = mocap("bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh");

nlohmann::json parse_or_fail(const std::string& text) {
    nlohmann::json json = nlohmann::json::parse(text, nullptr, false);
    if (json.is_discarded()) FAIL("not JSON: " + text);
    return json;
}

CommandResult evaluate(const std::string& arguments) { return run_cli("evaluate " + arguments); }

std::string synth_walk(const std::string& dir, const std::string& method, int seed, const std::string& report = "") {
    const std::string out = dir + "/" + method + "-" + std::to_string(seed) + ".bvh";
    const CommandResult r = run_cli("synth " + shell_quote(kWalk) + " --method " + method + " --frames 1034 --seed " +
                                    std::to_string(seed) + " -o " + shell_quote(out) +
                                    (report.empty() ? "" : " --report " + shell_quote(report)));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    return out;
}

}  // namespace

TEST_CASE("evaluate: the input against itself covers it all at zero diversity") {
    const CommandResult r = evaluate(shell_quote(kWalk) + " --output " + shell_quote(kWalk) + " --json");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const nlohmann::json json = parse_or_fail(r.out);
    CHECK(json["coverage"].get<double>() == 1.0);
    CHECK(json["global_diversity"].get<double>() == Approx(0.0).margin(1e-9));
    CHECK(json["local_diversity"].get<double>() == Approx(0.0).margin(1e-9));
    CHECK_FALSE(json.contains("inter_diversity"));
    CHECK(json["joints"]["count"] == 31);
    CHECK(json["joints"]["names"][0] == "Hips");
    CHECK(json["contact_joints"].size() == 4);
    CHECK(json["fps"].get<double>() == Approx(30.0));
    CHECK(json["frames"]["inputs"][0] == 130);  // 517 frames at 120 fps (rest frame left out), every 4th
    CHECK(json["inputs"][0] == kWalk);

    const CommandResult at_120 = evaluate(shell_quote(kWalk) + " --output " + shell_quote(kWalk) + " --json --fps 120");
    REQUIRE(at_120.exit_code == 0);
    CHECK(parse_or_fail(at_120.out)["frames"]["inputs"][0] == 517);
}

TEST_CASE("evaluate: two synthesized walks, as text and JSON with inter diversity") {
    const std::string dir = scratch_dir("cli-evaluate");
    const std::string report = dir + "/report.json";
    const std::string a = synth_walk(dir, "patch", 1, report), b = synth_walk(dir, "patch", 2);
    const std::string outputs = " --output " + shell_quote(a) + " " + shell_quote(b);

    const CommandResult text = evaluate(shell_quote(kWalk) + outputs);
    INFO(text.err);
    REQUIRE(text.exit_code == 0);
    CHECK(text.out.find("coverage") != std::string::npos);
    CHECK(text.out.find("global diversity") != std::string::npos);
    CHECK(text.out.find("inter diversity") != std::string::npos);

    const CommandResult r = evaluate(shell_quote(kWalk) + outputs + " --json");
    REQUIRE(r.exit_code == 0);
    const nlohmann::json json = parse_or_fail(r.out);
    CHECK(json["per_output"].size() == 2);
    CHECK(json["frames"]["outputs"][0] == 259);  // 1034 frames, every 4th
    CHECK(json["coverage"].get<double>() > 0.5);
    CHECK(json["global_diversity"].get<double>() > 0.0);
    REQUIRE(json.contains("inter_diversity"));
    CHECK(json["inter_diversity"].get<double>() > 0.0);  // two seeds differ

    // The synthesis report carries the same figures for its output.
    const nlohmann::json synth_report = parse_or_fail(read_file(report));
    const nlohmann::json& single = synth_report["output"]["metrics"]["single_example"];
    REQUIRE(single.is_object());
    CHECK(single["coverage"].get<double>() == Approx(json["per_output"][0]["coverage"].get<double>()));
    CHECK(single["global_diversity"].get<double>() == Approx(json["per_output"][0]["global_diversity"].get<double>()));
}

TEST_CASE("evaluate: errors name the file") {
    const std::string missing = scratch_dir("cli-evaluate-errors") + "/missing.bvh";
    const CommandResult absent = evaluate(shell_quote(kWalk) + " --output " + shell_quote(missing));
    CHECK(absent.exit_code == 1);
    CHECK(absent.err.find("missing.bvh") != std::string::npos);

    const CommandResult other = evaluate(shell_quote(kWalk) + " --output " + shell_quote(kBandai));
    CHECK(other.exit_code == 1);
    CHECK(other.err.find("dataset-2_walk_normal_001.bvh") != std::string::npos);
    CHECK(other.err.find("skeleton") != std::string::npos);

    const CommandResult no_output = evaluate(shell_quote(kWalk));
    CHECK(no_output.exit_code == 2);
}
