// The one table of synthesis parameters (core/synth/settings.h), entry by entry: the CLI's
// --help states its range and default, the by-name setter accepts exactly its range, validate
// names a broken rule, and a project file round-trips every parameter at a non-default value.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <sstream>

#include "app/model/project_file.h"
#include "core/synth/settings.h"
#include "core/synth/settings_json.h"
#include "support.h"

using namespace motex;
using namespace motex::test;

namespace {

const std::string kWalk = mocap("cmu-bvh/motion-viewer/07_05.bvh");

std::string flag_of(const Parameter& p) {
    std::string flag = "--" + std::string(p.name);
    for (char& c : flag)
        if (c == '_') c = '-';
    return flag;
}

// Numbers as a user reads them: 200000, not 2e+05.
std::string number(double value) {
    if (value == std::trunc(value)) return std::to_string(static_cast<long long>(value));
    std::ostringstream out;
    out.precision(17);
    out << value;
    return out.str();
}

std::string with_unit(const std::string& text, const Parameter& p) {
    return p.unit.empty() ? text : text + " " + std::string(p.unit);
}

// What the help must say of the range, built from the entry's fields.
std::vector<std::string> stated_range(const Parameter& p) {
    const std::string bounds = number(p.min) + ".." + number(p.max);
    switch (p.type()) {
        case ParameterType::Int:
        case ParameterType::Double:
            return {with_unit(bounds, p)};
        case ParameterType::Uint64:
            return {"0..18446744073709551615"};
        case ParameterType::Bool:
            return {};
        case ParameterType::Choice:
            return {p.choices.begin(), p.choices.end()};
        case ParameterType::IntList:
        case ParameterType::DoubleList:
            return {"each " + with_unit(bounds, p), "at most " + std::to_string(p.max_entries)};
    }
    return {};
}

// What `help` says of `flag`: its line, and the lines indented below it where CLI11 moves a
// description that does not fit beside the flag.
std::string help_line(const std::string& help, const std::string& flag) {
    std::istringstream lines(help);
    std::string found;
    size_t indent = 0;
    for (std::string line; std::getline(lines, line);) {
        const size_t first = line.find_first_not_of(' ');
        if (!found.empty()) {
            if (first == std::string::npos || first <= indent || line[first] == '-') break;
            found += " " + line.substr(first);
            continue;
        }
        const bool whole_flag = line.compare(first == std::string::npos ? 0 : first, flag.size(), flag) == 0 &&
                                (first + flag.size() == line.size() || line[first + flag.size()] == ' ' ||
                                 line[first + flag.size()] == ',');
        if (first != std::string::npos && whole_flag) {
            found = line;
            indent = first;
        }
    }
    return found;
}

// A value that differs from the default, inside the range.
std::string non_default_text(const Parameter& p) {
    const std::string default_value = default_text(p);
    switch (p.type()) {
        case ParameterType::Int:
        case ParameterType::Double:
            return default_value == number(p.max) ? number(p.min) : number(p.max);
        case ParameterType::Uint64:
            return "18446744073709551615";
        case ParameterType::Bool:
            return default_value == "on" ? "off" : "on";
        case ParameterType::Choice:
            return std::string(default_value == p.choices[0] ? p.choices[1] : p.choices[0]);
        case ParameterType::IntList:
        case ParameterType::DoubleList:
            return number(p.min) + "," + number(p.max) + "," + number(p.min);
    }
    return "";
}

Status set(SynthesisSettings& settings, const Parameter& p, const std::string& text) {
    return set_parameter(settings, p.name, text);
}

// Refused, naming the rule, and leaving the settings as they were.
void check_refused(const Parameter& p, const std::string& text) {
    SynthesisSettings settings;
    const Status refused = set(settings, p, text);
    INFO(p.name << " = '" << text << "'");
    REQUIRE_FALSE(refused);
    CHECK(refused.error().message.rfind("expected " + std::string(p.name), 0) == 0);
    CHECK(settings == SynthesisSettings{});
}

void check_accepted(const Parameter& p, const std::string& text, const std::string& read_back) {
    SynthesisSettings settings;
    const Status accepted = set(settings, p, text);
    INFO(p.name << " = '" << text << "': " << (accepted ? std::string("ok") : accepted.error().message));
    REQUIRE(accepted);
    CHECK(parameter_text(settings, p) == read_back);
    CHECK(validate(settings));
}

}  // namespace

TEST_CASE("the table: names, defaults inside the ranges, lookup by name and alias", "[settings]") {
    const std::vector<Parameter>& table = synthesis_parameters();
    CHECK(table.size() == 21);
    CHECK(validate(SynthesisSettings{}));
    for (const Parameter& p : table) {
        INFO(p.name);
        CHECK(find_parameter(p.name) == &p);
        for (const std::string_view alias : p.aliases) CHECK(find_parameter(alias) == &p);
        CHECK(p.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") == std::string_view::npos);
        CHECK_FALSE(p.help.empty());
        CHECK(p.methods != 0);
    }
    CHECK(find_parameter("pca")->name == "pca_coefficients");
    CHECK(find_parameter("strides")->name == "stride_order");
    CHECK(find_parameter("reference")->name == "brute_force");
    CHECK(find_parameter("neighbourhood") == nullptr);
    CHECK(applies_to(*find_parameter("neighborhood"), Method::Joint));
    CHECK_FALSE(applies_to(*find_parameter("neighborhood"), Method::Patch));
    CHECK(help_text(*find_parameter("neighborhood")) ==
          "pixel/joint: previous frames compared, Gaussian-weighted [1..1000 frames; default 20]");
    CHECK(range_text(*find_parameter("pca_coefficients")) ==
          "comma-separated, each -10..10 sigma, at most 4096, or none");
}

TEST_CASE("synth --help and batch --help state every parameter's range and default", "[settings][cli]") {
    for (const char* command : {"synth", "batch"}) {
        const CommandResult r = run_cli(std::string(command) + " --help");
        REQUIRE(r.exit_code == 0);
        for (const Parameter& p : synthesis_parameters()) {
            const std::string line = help_line(r.out, flag_of(p));
            INFO(command << " " << flag_of(p) << ": " << line);
            REQUIRE_FALSE(line.empty());
            for (const std::string& range : stated_range(p)) CHECK(line.find(range) != std::string::npos);
            CHECK(line.find("default " + default_text(p) + "]") != std::string::npos);
        }
        // One entry spelled out by hand, in case the table and its help went wrong together.
        CHECK(help_line(r.out, "--frames").find("output length [1..200000 frames; default 1200]") != std::string::npos);
        // The old spellings still work but are not advertised.
        CHECK(help_line(r.out, "--pca-coeffs").empty());
    }
}

TEST_CASE("the by-name setter accepts exactly the table's range", "[settings]") {
    for (const Parameter& p : synthesis_parameters()) {
        DYNAMIC_SECTION(p.name) {
            switch (p.type()) {
                case ParameterType::Int: {
                    const long long lo = static_cast<long long>(p.min), hi = static_cast<long long>(p.max);
                    check_accepted(p, std::to_string(lo), std::to_string(lo));
                    check_accepted(p, std::to_string(hi), std::to_string(hi));
                    check_refused(p, std::to_string(lo - 1));
                    check_refused(p, std::to_string(hi + 1));
                    check_refused(p, "1.5");
                    check_refused(p, "");
                    break;
                }
                case ParameterType::Double:
                    check_accepted(p, number(p.min), number(p.min));
                    check_accepted(p, number(p.max), number(p.max));
                    check_refused(p, number(p.min - 1e-9));
                    check_refused(p, number(p.max + 1e-9));
                    check_refused(p, "nan");
                    break;
                case ParameterType::Uint64:
                    check_accepted(p, "0", "0");
                    check_accepted(p, "18446744073709551615", "18446744073709551615");
                    check_refused(p, "-1");
                    check_refused(p, "18446744073709551616");
                    break;
                case ParameterType::Bool:
                    for (const char* on : {"on", "true", "1"}) check_accepted(p, on, "on");
                    for (const char* off : {"off", "false", "0"}) check_accepted(p, off, "off");
                    check_refused(p, "yes");
                    break;
                case ParameterType::Choice:
                    for (const std::string_view choice : p.choices)
                        check_accepted(p, std::string(choice), std::string(choice));
                    check_refused(p, "Pixel");
                    check_refused(p, "");
                    break;
                case ParameterType::IntList:
                case ParameterType::DoubleList: {
                    check_accepted(p, "none", "none");
                    check_accepted(p, "", "none");
                    const std::string ends = number(p.min) + "," + number(p.max);
                    check_accepted(p, ends, ends);
                    std::string longest = number(p.max);
                    for (int i = 1; i < p.max_entries; ++i) longest += "," + number(p.max);
                    check_accepted(p, longest, longest);
                    check_refused(p, longest + "," + number(p.max));
                    const double step = p.type() == ParameterType::IntList ? 1.0 : 1e-9;
                    check_refused(p, number(p.min - step));
                    check_refused(p, ends + "," + number(p.max + step));
                    check_refused(p, "1,x");
                    break;
                }
            }
        }
    }
    SECTION("by alias, and an unknown name lists the known ones") {
        SynthesisSettings settings;
        REQUIRE(set_parameter(settings, "pca", "0.5,-1.25"));
        CHECK(settings.pca_coefficients == std::vector<double>{0.5, -1.25});
        const Status unknown = set_parameter(settings, "neighbourhood", "5");
        REQUIRE_FALSE(unknown);
        CHECK(unknown.error().message.rfind("expected a synthesis parameter (method, frames, seed,", 0) == 0);
    }
}

TEST_CASE("validate refuses out-of-range settings and names the broken rule", "[settings][invalid]") {
    const auto refusal = [](const SynthesisSettings& s) {
        const Status checked = validate(s);
        return checked ? std::string("ok") : checked.error().message;
    };
    SynthesisSettings s;
    s.neighborhood = 0;
    CHECK(refusal(s) == "expected neighborhood between 1 and 1000, got 0");
    s = {};
    s.frames = kMaxSynthesisFrames + 1;
    CHECK(refusal(s) == "expected frames between 1 and 200000, got 200001");
    s = {};
    s.overlap = kMaxOverlapFrames + 1;
    CHECK(refusal(s) == "expected overlap between 1 and 2048, got 2049");
    s = {};
    s.epsilon = std::nan("");
    CHECK(refusal(s) == "expected epsilon between 0 and 100, got nan");
    s = {};
    s.method = static_cast<Method>(7);
    CHECK(refusal(s) == "expected method pixel, patch, tile, pca, joint or multiscale, got 7");
    s = {};
    s.pca_coefficients = {1.0, 10.5};
    CHECK(refusal(s) == "expected pca_coefficients[1] between -10 and 10, got 10.5");
    s = {};
    s.stride_order.assign(4097, 0);
    CHECK(refusal(s) == "expected at most 4096 entries in stride_order, got 4097");
    s = {};
    s.stride_order = {-1};
    CHECK(refusal(s) == "expected stride_order[0] between 0 and 200000, got -1");

    // Every integer entry just past either end.
    for (const Parameter& p : synthesis_parameters()) {
        if (p.type() != ParameterType::Int) continue;
        for (const double outside : {p.min - 1, p.max + 1}) {
            SynthesisSettings bad;
            bad.*std::get<int SynthesisSettings::*>(p.field) = static_cast<int>(outside);
            INFO(p.name << " = " << outside);
            CHECK(refusal(bad) == "expected " + std::string(p.name) + " between " + number(p.min) + " and " +
                                      number(p.max) + ", got " + number(outside));
        }
    }
}

TEST_CASE("the JSON report and a project file hold every parameter under its table name", "[settings][project]") {
    SynthesisSettings changed;
    for (const Parameter& p : synthesis_parameters()) REQUIRE(set(changed, p, non_default_text(p)));
    for (const Parameter& p : synthesis_parameters()) {
        INFO(p.name);
        CHECK(parameter_text(changed, p) != default_text(p));
    }

    const nlohmann::json report = settings_json(changed);
    CHECK(report.size() == synthesis_parameters().size() + 1);  // and the clips' boundaries
    CHECK(report["pca_coefficients"] == nlohmann::json::array({-10, 10, -10}));
    CHECK(report["method"] == "pixel");
    CHECK(report["seed"] == std::numeric_limits<std::uint64_t>::max());

    app::DocumentState state;
    state.synthesis = changed;
    const std::string path = scratch_dir("settings-table") + "/all.motex.json";
    const std::string text = app::project_json(state, path);
    Result<app::ProjectFile> reopened = app::parse_project(text, path);
    REQUIRE(reopened);
    for (const Parameter& p : synthesis_parameters()) {
        INFO(p.name);
        CHECK(parameter_text(reopened->state.synthesis, p) == parameter_text(changed, p));
    }
    CHECK(reopened->state.synthesis == changed);
    CHECK(app::project_json(reopened->state, path) == text);

    SECTION("the key \"pca\" of project files before the table still reads") {
        const std::string old = R"({"format": "motex-project", "version": 1, "clips": [],
                                    "synthesis": {"method": "pca", "pca": [0.5, -1.25]}})";
        Result<app::ProjectFile> project = app::parse_project(old, path);
        REQUIRE(project);
        CHECK(project->state.synthesis.method == Method::Pca);
        CHECK(project->state.synthesis.pca_coefficients == std::vector<double>{0.5, -1.25});
    }
    SECTION("a project refuses what the setter refuses") {
        const std::string bad = R"({"format": "motex-project", "version": 1, "clips": [],
                                    "synthesis": {"neighborhood": 1001}})";
        Result<app::ProjectFile> project = app::parse_project(bad, path);
        REQUIRE_FALSE(project);
        CHECK(project.error().message == "expected neighborhood between 1 and 1000, got '1001' (in \"synthesis\")");
    }
}

TEST_CASE("synth refuses a flag out of the table's range, naming the flag as typed", "[settings][cli]") {
    const std::string out = scratch_dir("settings-table-cli") + "/never.bvh";
    const auto refused = [&](const std::string& arguments, const std::string& expected) {
        const CommandResult r = run_cli("synth " + shell_quote(kWalk) + " " + arguments + " -o " + shell_quote(out));
        INFO(arguments << "\n" << r.err);
        CHECK(r.exit_code == 2);
        CHECK(r.err.find(expected) != std::string::npos);
    };
    refused("--neighborhood 1001", "--neighborhood: expected neighborhood between 1 and 1000, got '1001'");
    refused("--pca-coeffs 20", "--pca-coeffs: expected pca_coefficients as comma-separated numbers between -10 and 10");
    refused("--strides 0,x", "--strides: expected stride_order");
    refused("--seconds 5000", "expected frames between 1 and 200000, got 6000");  // about 120 fps
}
