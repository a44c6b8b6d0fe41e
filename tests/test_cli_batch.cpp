// motex-cli batch: a folder of real clips (BVH, ASF/AMC) plus a broken one, synthesized one by
// one; outputs re-import, the CSV has a line per clip, the broken file is named and the batch
// goes on; memory does not grow from clip to clip.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "core/io/atomic_file.h"
#include "core/io/motion_file.h"
#include "support.h"

using namespace motex;
using namespace motex::test;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

// The fields of one CSV line without quotes (the rows the tests read have none).
std::vector<std::string> fields_of(const std::string& line) {
    std::vector<std::string> fields;
    std::istringstream in(line);
    for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    return fields;
}

int column_index(const std::string& header, const std::string& name) {
    const std::vector<std::string> names = fields_of(header);
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return static_cast<int>(i);
    FAIL("no column " << name << " in " << header);
    return -1;
}

void link(const std::string& target, const std::string& link_path) {
    fs::create_directories(fs::path(link_path).parent_path());
    fs::create_symlink(target, link_path);
}

}  // namespace

TEST_CASE("batch over 3 real clips and a broken one: 3 outputs, 4 CSV lines, exit 1 naming the bad file",
          "[cli][batch]") {
    const std::string dir = scratch_dir("cli-batch");
    const std::string clips = dir + "/clips";
    link(mocap("cmu-bvh/motion-viewer/07_05.bvh"), clips + "/07_05.bvh");
    link(mocap("bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh"), clips + "/bandai/walk.bvh");
    // An AMC found with the single .asf beside it, one folder down.
    link(mocap("cmu-amc/mocapPlayer/07_02-walk.amc"), clips + "/amc/07_02-walk.amc");
    link(mocap("cmu-amc/mocapPlayer/07-walk.asf"), clips + "/amc/07-walk.asf");
    REQUIRE(write_file_atomic(clips + "/broken.bvh", "HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 0\n"));
    REQUIRE(write_file_atomic(clips + "/notes.txt", "not a clip: skipped"));

    const std::string out = dir + "/out", csv = dir + "/report.csv";
    const CommandResult r = run_cli("batch " + shell_quote(clips) + " --method patch --frames 600 --seed 3 --out-dir " +
                                    shell_quote(out) + " --report-csv " + shell_quote(csv));
    INFO(r.out << r.err);
    CHECK(r.exit_code == 1);
    // The broken file's error names it (with a line), and only it failed.
    CHECK(r.err.find(clips + "/broken.bvh:") != std::string::npos);
    CHECK(r.err.find("error: expected") != std::string::npos);
    CHECK(lines_of(r.err).size() == 1);
    CHECK(r.out.find("batch: 4 clip(s), 3 ok, 1 failed") != std::string::npos);

    // Three outputs that re-import at the requested length and the inputs' frame rates.
    const std::vector<std::pair<std::string, double>> expected = {
        {"07_05.bvh", 120.0}, {"walk.bvh", 30.0}, {"07_02-walk.bvh", 120.0}};
    for (const auto& [name, fps] : expected) {
        Result<Motion> back = load_motion(out + "/" + name);
        INFO(name);
        REQUIRE(back);
        CHECK(back->frame_count() == 600);
        CHECK(back->fps == Approx(fps));
    }
    CHECK_FALSE(fs::exists(out + "/broken.bvh"));
    int outputs = 0;
    for (const fs::directory_entry& entry : fs::directory_iterator(out)) outputs += entry.is_regular_file() ? 1 : 0;
    CHECK(outputs == 3);

    // The CSV: a header, then one line per clip in path order.
    const std::vector<std::string> rows = lines_of(read_file(csv));
    REQUIRE(rows.size() == 5);
    const int file = column_index(rows[0], "file"), status = column_index(rows[0], "status");
    const int frames_in = column_index(rows[0], "frames_in"), frames_out = column_index(rows[0], "frames_out");
    const int coverage = column_index(rows[0], "coverage"), rss = column_index(rows[0], "rss_mb");
    const int peak = column_index(rows[0], "peak_rss_mb"), skate = column_index(rows[0], "skate_after");
    const std::vector<std::string> files = {clips + "/07_05.bvh", clips + "/amc/07_02-walk.amc",
                                            clips + "/bandai/walk.bvh", clips + "/broken.bvh"};
    const std::vector<int> input_frames = {517, 415, 273, 0};  // 07_05 without its rest frame
    for (int i = 0; i < 4; ++i) {
        const std::vector<std::string> f = fields_of(rows[static_cast<size_t>(i) + 1]);
        INFO(rows[static_cast<size_t>(i) + 1]);
        REQUIRE(f.size() >= 14);
        CHECK(f[static_cast<size_t>(file)] == files[static_cast<size_t>(i)]);
        CHECK(f[static_cast<size_t>(status)] == (i < 3 ? "ok" : "error"));
        CHECK(std::stoi(f[static_cast<size_t>(frames_in)]) == input_frames[static_cast<size_t>(i)]);
        CHECK(std::stoi(f[static_cast<size_t>(frames_out)]) == (i < 3 ? 600 : 0));
        CHECK(std::stod(f[static_cast<size_t>(rss)]) > 1.0);
        CHECK(std::stod(f[static_cast<size_t>(peak)]) >= std::stod(f[static_cast<size_t>(rss)]));
        if (i < 3) {
            // A patch walk reproduces most of its input, and skates (GMD) about as much as real
            // walks do: their toes pass under 5 cm at speed (07_05 0.04, Bandai 0.29).
            CHECK(std::stod(f[static_cast<size_t>(coverage)]) > 0.5);
            CHECK(std::stod(f[static_cast<size_t>(skate)]) < 0.35);
        }
    }
    CHECK(rows[4].find("expected") != std::string::npos);
}

TEST_CASE("batch memory is flat: VmRSS after clip 20 is within 20 MB of clip 1", "[cli][batch][memory]") {
    const std::string dir = scratch_dir("cli-batch-flat");
    // The same real walk 20 times (a folder of links): every clip has the same working set,
    // so any growth is something kept from clip to clip.
    for (int i = 0; i < 20; ++i) {
        const std::string name = (i < 10 ? "walk0" : "walk") + std::to_string(i) + ".bvh";
        link(mocap("cmu-bvh/motion-viewer/07_03.bvh"), dir + "/clips/" + name);
    }
    const std::string csv = dir + "/report.csv";
#ifdef MOTEX_SANITIZED
    // AddressSanitizer holds freed memory back (256 MB of quarantine) to catch use after free:
    // the process would grow by every clip's garbage. Without quarantine its RSS means again
    // what it means in the normal build.
    const char* asan = std::getenv("ASAN_OPTIONS");
    const std::string options = std::string(asan != nullptr ? asan : "") + ":quarantine_size_mb=0";
    setenv("ASAN_OPTIONS", options.c_str(), 1);
#endif
    const CommandResult r = run_cli("batch " + shell_quote(dir + "/clips") + " --method tile --frames 4000 --out-dir " +
                                    shell_quote(dir + "/out") + " --format glb --report-csv " + shell_quote(csv));
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    const std::vector<std::string> rows = lines_of(read_file(csv));
    REQUIRE(rows.size() == 21);
    const int rss = column_index(rows[0], "rss_mb"), peak = column_index(rows[0], "peak_rss_mb");
    std::vector<double> rss_mb, peak_mb;
    for (std::size_t i = 1; i < rows.size(); ++i) {
        rss_mb.push_back(std::stod(fields_of(rows[i])[static_cast<size_t>(rss)]));
        peak_mb.push_back(std::stod(fields_of(rows[i])[static_cast<size_t>(peak)]));
    }
    INFO("VmRSS after clip 1 " << rss_mb.front() << " MB, after clip 20 " << rss_mb.back() << " MB; peak "
                               << peak_mb.front() << " -> " << peak_mb.back() << " MB");
    // A clip's working set is tens of MB (measured: peak 39 MB, VmRSS 19 MB after each clip),
    // so keeping even a part of each clip's motion, texture or result would break the bound.
    CHECK(peak_mb.front() > 25.0);
    CHECK(rss_mb.back() - rss_mb.front() < 20.0);
    CHECK(peak_mb.back() - peak_mb.front() < 20.0);
    // Every output was written (20 distinct names).
    int outputs = 0;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir + "/out"))
        outputs += entry.is_regular_file() ? 1 : 0;
    CHECK(outputs == 20);
}

TEST_CASE("batch: bad usage exits 2, no clips exits 1", "[cli][batch][invalid]") {
    const std::string dir = scratch_dir("cli-batch-invalid");
    const std::string walk = shell_quote(mocap("cmu-bvh/motion-viewer/07_05.bvh"));
    const std::string out = " --out-dir " + shell_quote(dir + "/out");
    CHECK(run_cli("batch " + walk + " --method warp" + out).exit_code == 2);
    CHECK(run_cli("batch " + walk + " --format gltf" + out).exit_code == 2);
    CHECK(run_cli("batch " + walk + " --frames 100 --seconds 2" + out).exit_code == 2);
    CHECK(run_cli("batch " + walk).exit_code == 2);  // --out-dir is required
    fs::create_directories(dir + "/empty");
    const CommandResult none = run_cli("batch " + shell_quote(dir + "/empty") + out);
    CHECK(none.exit_code == 1);
    CHECK(none.err.find("found none") != std::string::npos);
    const CommandResult missing = run_cli("batch " + shell_quote(dir + "/missing.bvh") + out);
    CHECK(missing.exit_code == 1);
    CHECK(missing.err.find(dir + "/missing.bvh") != std::string::npos);
}

TEST_CASE("batch takes its inputs in path order and each once, whatever order they are given in", "[cli][batch]") {
    const std::string dir = scratch_dir("cli-batch-order");
    link(mocap("cmu-bvh/motion-viewer/07_05.bvh"), dir + "/clips/a.bvh");
    link(mocap("cmu-bvh/motion-viewer/07_03.bvh"), dir + "/clips/b.bvh");
    const std::string a = shell_quote(dir + "/clips/a.bvh"), b = shell_quote(dir + "/clips/b.bvh");
    const std::string csv = dir + "/report.csv";
    // As an unsorted glob, or a list with a clip twice, would give them.
    const CommandResult r = run_cli("batch " + b + " " + a + " " + b + " --method patch --frames 120 --out-dir " +
                                    shell_quote(dir + "/out") + " --report-csv " + shell_quote(csv));
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("batch: 2 clip(s), 2 ok, 0 failed") != std::string::npos);
    const std::vector<std::string> rows = lines_of(read_file(csv));
    REQUIRE(rows.size() == 3);
    CHECK(fields_of(rows[1]).at(0) == dir + "/clips/a.bvh");
    CHECK(fields_of(rows[2]).at(0) == dir + "/clips/b.bvh");
    CHECK_FALSE(fs::exists(dir + "/out/b-2.bvh"));
}
