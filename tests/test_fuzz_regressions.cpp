// Every finding of the fuzz targets (tests/fuzz, scripts/fuzz.sh), replayed: the minimized
// input is tests/data/fuzz/<target>-<short-name>, and the parser must now give a clear error
// (a message naming the file and what was expected) where it used to crash, hang or misread.
#include <catch2/catch.hpp>
#include <string>

#include "app/model/project_file.h"
#include "core/io/asf_amc.h"
#include "core/io/bvh.h"
#include "core/io/text_scanner.h"
#include "support.h"

using namespace motex;
using motex::test::data;

namespace {

std::string fuzz_input(const std::string& name) {
    const std::string path = data("fuzz/" + name);
    std::string text;
    if (Status read = read_text_file(path, text); !read) FAIL(read.error().to_string());
    return text;
}

}  // namespace

// A clip path "//" was kept as "//" by lexically_normal, written relative to the project's
// folder as "..", and read back as "/": a save and load changed the project.
TEST_CASE("fuzz_project: a path with a leading double slash survives a round trip", "[fuzz][project]") {
    const std::string path = "/nonexistent-motex-fuzz/project.motex.json";
    Result<app::ProjectFile> project = app::parse_project(fuzz_input("project-double-slash.json"), path);
    REQUIRE(project.ok());
    REQUIRE(project->state.clips.size() == 3);
    CHECK(project->state.clips[0].path == "/walks/07_15.bvh");
    CHECK(project->state.clips[1].path == "/");
    CHECK(project->state.clips[2].path == "/walks/07_05.bvh");
    Result<app::ProjectFile> back =
        app::parse_project(app::project_json(project->state, path, project->autosave_of), path);
    REQUIRE(back.ok());
    CHECK(back->state == project->state);
    CHECK(app::normalized_path("//tmp//x/../y.bvh") == "/tmp/y.bvh");
}

// nlohmann throws out_of_range (not parse_error) for a number beyond a double; the project
// parser caught only parse_error, so the app terminated on such a file.
TEST_CASE("fuzz_project: a number too large for a double is an error, not a crash", "[fuzz][project]") {
    Result<app::ProjectFile> project = app::parse_project(fuzz_input("project-number-overflow.json"), "p.motex.json");
    REQUIRE_FALSE(project.ok());
    CHECK(project.error().file == "p.motex.json");
    CHECK(project.error().message.find("expected a JSON project file") == 0);
    CHECK(project.error().message.find("number overflow") != std::string::npos);
}

// parse_double skipped a leading '+' and let fast_float read the rest, so "+-0" (and "+-1"
// in a BVH frame) was taken for a number.
TEST_CASE("fuzz_numbers: a number has one sign at most", "[fuzz][numbers]") {
    double value = 42.0;
    CHECK_FALSE(parse_double(fuzz_input("numbers-plus-minus.txt"), value));
    CHECK_FALSE(parse_double("++1", value));
    CHECK(value == 42.0);
    REQUIRE(parse_double("+1.5", value));
    CHECK(value == 1.5);
    long long integer = 0;
    CHECK_FALSE(parse_int("+-7", integer));

    Result<Motion> motion = parse_bvh(fuzz_input("numbers-plus-minus.bvh"), "plus-minus.bvh");
    REQUIRE_FALSE(motion.ok());
    CHECK(motion.error().message == "expected a number, found '+-1'");
    CHECK(motion.error().line == 10);
    CHECK(motion.error().column == 1);
}

// A bone's limits were kept one per dof read so far; a second 'dof' line after them (or a
// second 'limits') left more limits than dofs, and building the joint read past the dofs.
TEST_CASE("fuzz_asf: limits belong to one dof line, before them", "[fuzz][asf]") {
    Result<AsfSkeleton> found = parse_asf(fuzz_input("asf-dof-after-limits.asf"), "found.asf");
    REQUIRE_FALSE(found.ok());
    CHECK(found.error().file == "found.asf");
    CHECK(found.error().message == "expected 'dof' before 'limits', found another 'dof' after them");
    Result<AsfSkeleton> twice = parse_asf(fuzz_input("asf-limits-twice.asf"), "twice.asf");
    REQUIRE_FALSE(twice.ok());
    CHECK(twice.error().message == "expected one 'limits' per bone, found a second");
    CHECK(twice.error().line == 18);
    CHECK(twice.error().column == 6);
}

// A joint name is the rest of its line. "JOINT Leg{\v{" kept the name "JOINT Leg{\v" (the
// last '{' taken for the block's, the vertical tab not trimmed as the line's blanks are);
// written back as "JOINT JOINT Leg{\v" it read as the name "JOINT Leg" and a '{' too many:
// a saved file that did not open again. Names the writer cannot give back (control
// characters, braces) are now refused on read, at the offending byte.
TEST_CASE("fuzz_bvh: a joint name with a brace and a vertical tab is refused where it is read", "[fuzz][bvh]") {
    Result<Motion> motion = parse_bvh(fuzz_input("bvh-joint-name-brace-vt.bvh"), "brace.bvh");
    REQUIRE_FALSE(motion.ok());
    CHECK(motion.error().to_string() ==
          "brace.bvh:6:17: error: expected a joint name without control characters or braces, found '{' in "
          "'JOINT Leg{\\x0b'");
    // Without the brace, the tab inside the name is refused the same way; the name made of
    // keywords and spaces round-trips.
    std::string text = fuzz_input("bvh-joint-name-brace-vt.bvh");
    text.replace(text.find("JOINT Leg{\v{"), 12, "JOINT Le\vg {");
    Result<Motion> tab = parse_bvh(text, "tab.bvh");
    REQUIRE_FALSE(tab.ok());
    CHECK(tab.error().line == 6);
    CHECK(tab.error().column == 16);
    text.replace(text.find("JOINT Le\vg {"), 12, "JOINT Leg {");
    Result<Motion> spaced = parse_bvh(text, "spaced.bvh");
    REQUIRE(spaced.ok());
    CHECK(spaced->skeleton.joints[1].name == "JOINT Leg");
    Result<Motion> back = parse_bvh(write_bvh(*spaced), "back.bvh");
    REQUIRE(back.ok());
    CHECK(back->skeleton.joints[1].name == "JOINT Leg");
}
