// The script's one table of commands (app/model/script.h script_commands()): for every entry the
// help names it with its arguments, the dispatcher accepts exactly the argument counts its
// syntax shows, and an unknown command's error lists every command.
#include <algorithm>
#include <catch2/catch.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/model/editor.h"
#include "app/model/script.h"
#include "core/synth/settings.h"

using namespace motex;
using namespace motex::app;

namespace {

// A host that never gets called: every case here fails before a command runs.
struct UnusedHost : ScriptHost {
    Status show_frame(int) override { return make_error("", "unexpected show_frame"); }
    Result<int> synthesize() override { return make_error("", "unexpected synthesize"); }
    Status export_synthesis(const std::string& path) override { return make_error(path, "unexpected export"); }
    Status screenshot(const std::string& path, std::optional<int>) override {
        return make_error(path, "unexpected shot");
    }
    void after_line(const ScriptLine&) override {}
    void crash() override { FAIL("a usage error ran the command"); }
};

Status run_words(const std::vector<std::string>& words) {
    Editor editor;
    UnusedHost host;
    std::string log;
    return run_script({ScriptLine{1, words}}, "t.script", editor, host, log);
}

std::vector<std::string> split(const std::string& text, const std::string& separator) {
    std::vector<std::string> out;
    size_t start = 0;
    for (size_t at = text.find(separator); at != std::string::npos; at = text.find(separator, start)) {
        out.push_back(text.substr(start, at - start));
        start = at + separator.size();
    }
    out.push_back(text.substr(start));
    return out;
}

// The argument words a command's syntax shows: required ones, and all of them ([optional] too).
struct Shown {
    size_t required = 0, all = 0;
    bool repeats = false;  // the last word ends in "...": one or more
};

Shown shown_arguments(const std::string& arguments) {
    Shown shown;
    bool optional = false;
    std::istringstream words(arguments);
    for (std::string word; words >> word;) {
        if (word.front() == '[') optional = true;
        ++shown.all;
        if (!optional) ++shown.required;
        if (word.back() == ']') optional = false;
        shown.repeats = word.size() > 3 && word.ends_with("...") && word.find(',') == std::string::npos;
    }
    return shown;
}

}  // namespace

TEST_CASE("the script's help names every command of the table with its arguments", "[app-model][script]") {
    const std::vector<ScriptCommand>& commands = script_commands();
    REQUIRE(commands.size() == 32);
    const std::vector<std::string> lines = split(script_help_text(), "\n");
    for (const ScriptCommand& command : commands) {
        INFO(command.name);
        CHECK(!command.help.empty());
        CHECK(find_script_command(command.name) == &command);
        const std::string usage = command.usage();
        bool named = false;
        for (const std::string& line : lines)
            named = named || line == "  " + usage || line.starts_with("  " + usage + "  ");
        CHECK(named);
    }
    for (const std::string& line : lines) CHECK(line.size() <= 100);
    CHECK(find_script_command("jump") == nullptr);
    CHECK(find_script_command("move-mark")->usage() == "move-mark FROM TO");
    CHECK(find_script_command("detect-marks")->usage() == "detect-marks");
}

TEST_CASE("set's help line names every parameter of core's table", "[app-model][script]") {
    const ScriptCommand* set = find_script_command("set");
    REQUIRE(set != nullptr);
    CHECK(set->usage() == "set PARAM VALUE");
    for (const Parameter& parameter : synthesis_parameters()) {
        INFO(parameter.name);
        CHECK(set->help.find(std::string(parameter.name)) != std::string::npos);
    }
    CHECK(set->help.find("neighborhood, weighting, top_k") != std::string::npos);
}

TEST_CASE("the dispatcher takes exactly the argument counts each command's syntax shows", "[app-model][script]") {
    for (const ScriptCommand& command : script_commands()) {
        INFO(command.usage());
        const Shown shown = shown_arguments(command.arguments);
        CHECK(command.min_args == shown.required);
        if (shown.repeats) {
            CHECK(command.max_args > command.min_args);
        } else {
            CHECK(command.max_args == shown.all);
        }
        const std::string expected = "t.script:1: error: " + command.name + ": expected " + command.usage();
        std::vector<std::string> too_many(command.max_args + 2, "1");
        too_many.front() = command.name;
        const Status over = run_words(too_many);
        REQUIRE_FALSE(over);
        CHECK(over.error().to_string() == expected);
        if (command.min_args > 0) {
            std::vector<std::string> too_few(command.min_args, "1");
            too_few.front() = command.name;
            const Status under = run_words(too_few);
            REQUIRE_FALSE(under);
            CHECK(under.error().to_string() == expected);
        }
    }
}

TEST_CASE("an unknown command's error lists every command, in alphabetical order", "[app-model][script]") {
    const Status ran = run_words({"jump", "4"});
    REQUIRE_FALSE(ran);
    const std::string message = ran.error().to_string();
    const std::string head = "t.script:1: error: expected a command (", tail = "), got 'jump'";
    REQUIRE(message.starts_with(head));
    REQUIRE(message.ends_with(tail));
    const std::vector<std::string> listed =
        split(message.substr(head.size(), message.size() - head.size() - tail.size()), ", ");
    CHECK(listed.size() == script_commands().size());
    for (const ScriptCommand& command : script_commands()) {
        INFO(command.name);
        CHECK(std::find(listed.begin(), listed.end(), command.name) != listed.end());
    }
    CHECK(std::is_sorted(listed.begin(), listed.end()));
    CHECK(listed.front() == "add-mark");
    CHECK(listed.back() == "wait-progress");
}
