// The app's file handling without a window: which files open, the drag-and-drop rule (the
// first openable file opens, the others are reported), the file browser's folder listing and
// the export the dialog runs, on a real clip.
#include <catch2/catch.hpp>
#include <filesystem>

#include "app/model/editor.h"
#include "app/model/export_request.h"
#include "app/model/folder_listing.h"
#include "app/model/open_files.h"
#include "core/io/atomic_file.h"
#include "core/io/motion_file.h"
#include "support.h"

using namespace motex;
using namespace motex::app;
using namespace motex::test;

namespace {

const std::string kWalk = mocap("cmu-bvh/motion-viewer/07_05.bvh");
const std::string kBroken = data("app/broken.bvh");
const std::string kTiny = data("app/tiny_figure.bvh");

std::vector<std::string> entry_names(const FolderListing& listing) {
    std::vector<std::string> out;
    for (const FolderEntry& e : listing.entries) out.push_back((e.is_folder ? "/" : "") + e.name);
    return out;
}

}  // namespace

TEST_CASE("openable files are motions and projects, whatever the case of the extension", "[open-files]") {
    CHECK(is_openable_path("/walks/07_05.bvh"));
    CHECK(is_openable_path("07_05-walk.AMC"));
    CHECK(is_openable_path("a.gltf"));
    CHECK(is_openable_path("a.GLB"));
    CHECK(is_openable_path("walk.motex.json"));
    CHECK_FALSE(is_openable_path("07-walk.asf"));
    CHECK(is_listed_motion_file("07-walk.asf"));
    CHECK_FALSE(is_openable_path("notes.txt"));
    CHECK_FALSE(is_openable_path("bvh"));
    CHECK_FALSE(is_openable_path(""));
}

TEST_CASE("a drop opens the first file that opens and reports the others", "[open-files][drop]") {
    Editor editor;
    std::vector<std::string> tried;
    const auto open = [&](const std::string& path) {
        tried.push_back(std::filesystem::path(path).filename().string());
        return editor.open_clip(path);
    };

    SECTION("a bad file first, then a good one, then another good one") {
        const DropOutcome outcome = open_first_openable({kBroken, kWalk, kTiny}, open);
        CHECK(tried == std::vector<std::string>{"broken.bvh", "07_05.bvh"});
        CHECK(outcome.opened == kWalk);
        REQUIRE(outcome.failures.size() == 1);
        CHECK(outcome.failures[0].find("broken.bvh:") != std::string::npos);
        CHECK(outcome.ignored == std::vector<std::string>{kTiny});
        CHECK(editor.current_frame_count() == 517);
        const std::string text = describe_drop(outcome);
        CHECK(text.find("Opened 07_05.bvh.") == 0);
        CHECK(text.find("left out: tiny_figure.bvh") != std::string::npos);
    }
    SECTION("nothing openable: every file is reported and nothing is tried") {
        const DropOutcome outcome = open_first_openable({"/x/notes.txt", "/x/07-walk.asf"}, open);
        CHECK(tried.empty());
        CHECK(outcome.opened.empty());
        REQUIRE(outcome.failures.size() == 2);
        CHECK(outcome.failures[0] == "notes.txt: expected a .bvh, .amc, .gltf, .glb motion or a .json project");
        CHECK(outcome.failures[1].find("07-walk.asf: expected") == 0);
        CHECK(describe_drop(outcome).find("Nothing was opened.") == 0);
        CHECK(editor.current_frame_count() == 0);
    }
    SECTION("an .asf dropped with its .amc is the skeleton, not a problem") {
        // A folder with one skeleton: the .amc finds it (the fixtures' folder holds two).
        const std::string dir = scratch_dir("open-files-amc");
        std::filesystem::copy_file(data("asf/tiny.asf"), dir + "/tiny.asf");
        std::filesystem::copy_file(data("asf/tiny.amc"), dir + "/tiny.amc");
        const DropOutcome outcome = open_first_openable({dir + "/tiny.asf", dir + "/tiny.amc"}, open);
        CHECK(outcome.opened == dir + "/tiny.amc");
        CHECK(outcome.failures.empty());
        CHECK(outcome.ignored.empty());
        CHECK(tried == std::vector<std::string>{"tiny.amc"});
        CHECK(editor.current_frame_count() > 0);
    }
    SECTION("only bad files: the document stays as it was") {
        REQUIRE(editor.open_clip(kWalk));
        REQUIRE(editor.add_mark(40));
        const DropOutcome outcome = open_first_openable({kBroken, data("app/missing.bvh")}, open);
        CHECK(outcome.opened.empty());
        CHECK(outcome.failures.size() == 2);
        REQUIRE(editor.state().current_clip() != nullptr);
        CHECK(std::filesystem::path(editor.state().current_clip()->path).filename() == "07_05.bvh");
        CHECK(editor.state().current_clip()->marks == std::vector<int>{40});
    }
}

TEST_CASE("the editor drops the cgspeed rest frame as motex-cli does", "[open-files][rest-frame]") {
    Editor editor;
    REQUIRE(editor.open_clip(kWalk));
    // 518 frames in the file: one synthetic T-pose, then the 517 frames of the AMC take.
    CHECK(editor.current_frame_count() == 517);
    const std::shared_ptr<const Motion> motion = editor.current_motion();
    REQUIRE(motion);
    REQUIRE(motion->warnings.size() == 1);
    CHECK(motion->warnings[0].find("synthetic rest pose") != std::string::npos);
    Result<Motion> raw = load_motion(kWalk);
    REQUIRE(raw);
    CHECK(raw->frame_count() == 518);
    for (int c = 0; c < raw->channel_count(); ++c) CHECK(motion->frames(0, c) == raw->frames(1, c));
    // A clip without that frame keeps every frame.
    REQUIRE(editor.open_clip(kTiny));
    CHECK(editor.current_frame_count() == 4);
    CHECK(editor.current_motion()->warnings.empty());
}

TEST_CASE("a folder lists its subfolders first, then the files that pass the filter", "[open-files][browser]") {
    const std::string dir = scratch_dir("open-files-listing");
    for (const char* name : {"b.bvh", "A.BVH", "c.txt", "walk.motex.json", ".hidden.bvh", "07-walk.asf"})
        REQUIRE(write_file_atomic(dir + "/" + name, "x"));
    for (const char* name : {"zeta", "Alpha", ".git"}) std::filesystem::create_directories(dir + "/" + name);

    Result<FolderListing> listing = list_folder(dir + "/zeta/..", is_listed_motion_file);
    REQUIRE(listing);
    CHECK(listing->folder == dir);
    CHECK(entry_names(*listing) ==
          std::vector<std::string>{"/Alpha", "/zeta", "07-walk.asf", "A.BVH", "b.bvh", "walk.motex.json"});
    CHECK_FALSE(listing->truncated);

    Result<FolderListing> all = list_folder(dir, [](const std::string&) { return true; });
    REQUIRE(all);
    CHECK(all->entries.size() == 7);

    CHECK(parent_folder(dir + "/zeta") == dir);
    CHECK(parent_folder(dir + "/zeta/") == dir);
    CHECK(parent_folder("/") == "/");

    SECTION("what is not a readable folder is an error naming it") {
        Result<FolderListing> missing = list_folder(dir + "/nope", is_listed_motion_file);
        REQUIRE_FALSE(missing);
        CHECK(missing.error().to_string() == dir + "/nope: error: expected a folder");
        Result<FolderListing> file = list_folder(dir + "/b.bvh", is_listed_motion_file);
        REQUIRE_FALSE(file);
        CHECK(file.error().message == "expected a folder");
    }
    SECTION("a folder of many files is cut off at the limit") {
        const std::string big = scratch_dir("open-files-big");
        for (size_t i = 0; i < kMaxFolderEntries + 5; ++i)
            REQUIRE(write_file_atomic(big + "/f" + std::to_string(i) + ".bvh", ""));
        Result<FolderListing> cut = list_folder(big, is_listed_motion_file);
        REQUIRE(cut);
        CHECK(cut->entries.size() == kMaxFolderEntries);
        CHECK(cut->truncated);
    }
}

TEST_CASE("the export dialog's request writes the clip as edited or the synthesized walk", "[open-files][export]") {
    const std::string dir = scratch_dir("open-files-export");
    Editor editor;
    SECTION("nothing open, nothing synthesized, a bad extension") {
        CHECK_FALSE(run_export({ExportSource::Original, dir + "/a.glb"}, editor, nullptr));
        REQUIRE(editor.open_clip(kWalk));
        Result<std::string> none = run_export({ExportSource::Synthesized, dir + "/s.glb"}, editor, nullptr);
        REQUIRE_FALSE(none);
        CHECK(none.error().message == "expected a synthesized walk to export: press Synthesize first");
        Result<std::string> txt = run_export({ExportSource::Original, dir + "/a.txt"}, editor, nullptr);
        REQUIRE_FALSE(txt);
        CHECK(txt.error().message.find("expected an output file ending in .bvh, .gltf or .glb") == 0);
        CHECK_FALSE(run_export({ExportSource::Original, ""}, editor, nullptr));
        CHECK_FALSE(std::filesystem::exists(dir + "/a.txt"));
    }
    SECTION("the trimmed clip as .bvh and a given motion as .glb") {
        REQUIRE(editor.open_clip(kWalk));
        REQUIRE(editor.set_trim(100, 299));
        Result<std::string> bvh = run_export({ExportSource::Original, dir + "/trim.bvh"}, editor, nullptr);
        REQUIRE(bvh);
        CHECK(*bvh == "wrote " + dir + "/trim.bvh (200 frames)");
        Result<Motion> back = load_motion(dir + "/trim.bvh");
        REQUIRE(back);
        CHECK(back->frame_count() == 200);
        Result<Motion> other = load_motion(kTiny);
        REQUIRE(other);
        Result<std::string> glb = run_export({ExportSource::Synthesized, dir + "/tiny.glb"}, editor, &*other);
        REQUIRE(glb);
        Result<Motion> glb_back = load_motion(dir + "/tiny.glb", LoadOptions{"", other->fps});
        REQUIRE(glb_back);
        CHECK(glb_back->frame_count() == other->frame_count());
    }
    CHECK(with_format_extension("/a/walk.bvh", ExportFormat::Glb) == "/a/walk.glb");
    CHECK(with_format_extension("/a/walk", ExportFormat::Gltf) == "/a/walk.gltf");
    ExportSource source = ExportSource::Original;
    CHECK(parse_export_source("synthesized", source));
    CHECK(source == ExportSource::Synthesized);
    CHECK_FALSE(parse_export_source("both", source));
}
