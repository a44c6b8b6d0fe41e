// motex-cli batch past one machine: four shards run at once through GNU parallel write exactly
// the unsharded batch's outputs, byte for byte, each output by one shard; a --resume redoes only
// the output that is missing, not counting the temporary file a killed run left; bad --shard
// values are refused.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "core/io/atomic_file.h"
#include "support.h"

using namespace motex;
using namespace motex::test;
namespace fs = std::filesystem;

namespace {

void link(const std::string& target, const std::string& link_path) {
    fs::create_directories(fs::path(link_path).parent_path());
    fs::create_symlink(target, link_path);
}

// Real clips in a folder: CMU AMC walks with their ASF, CMU and Bandai BVH, and two BVH with the
// same stem in different folders (so the batch names one of them "07_03-2"). Returns the clips
// in path order.
std::vector<std::string> make_library(const std::string& clips) {
    for (const char* take : {"07_01", "07_02", "07_04", "07_05", "07_06"})
        link(mocap(std::string("cmu-amc/mocapPlayer/") + take + "-walk.amc"), clips + "/amc/" + take + "-walk.amc");
    link(mocap("cmu-amc/mocapPlayer/07-walk.asf"), clips + "/amc/07-walk.asf");
    for (const char* take : {"07_01", "07_03", "09_06"})
        link(mocap(std::string("cmu-bvh/motion-viewer/") + take + ".bvh"), clips + "/bvh/" + take + ".bvh");
    link(mocap("cmu-bvh/motion-viewer/02_03.bvh"), clips + "/other/07_03.bvh");
    link(mocap("bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh"), clips + "/bandai/walk.bvh");
    std::vector<std::string> files;
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(clips))
        if (entry.path().extension() != ".asf" && !entry.is_directory()) files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

const std::string kSynthesis = " --method patch --frames 240 --seed 5";

// File name -> bytes of every file in `folder` (temporary files included, to be seen).
std::map<std::string, std::string> files_in(const std::string& folder) {
    std::map<std::string, std::string> files;
    for (const fs::directory_entry& entry : fs::directory_iterator(folder))
        files[entry.path().filename().string()] = read_file(entry.path().string());
    return files;
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

// A report row's file, status and output (the rows these tests read have no quoted fields).
struct ReportRow {
    std::string file, status, output;
};

std::vector<ReportRow> report_rows(const std::string& csv_path) {
    std::vector<ReportRow> rows;
    const std::vector<std::string> lines = lines_of(read_file(csv_path));
    for (std::size_t i = 1; i < lines.size(); ++i) {
        std::vector<std::string> fields;
        std::istringstream in(lines[i]);
        for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
        REQUIRE(fields.size() >= 13);
        rows.push_back({fields[0], fields[1], fields[12]});
    }
    return rows;
}

bool gnu_parallel_present() { return run_command("parallel --version").out.find("GNU parallel") != std::string::npos; }

}  // namespace

TEST_CASE("four shards under GNU parallel write exactly the unsharded batch, byte for byte, each output once",
          "[cli][batch][shard]") {
    if (!gnu_parallel_present()) {
        WARN("SKIP: GNU parallel is not installed (Debian package parallel; scripts/setup.sh installs it)");
        return;
    }
    const std::string dir = scratch_dir("cli-batch-shard");
    const std::vector<std::string> clips = make_library(dir + "/clips");
    REQUIRE(clips.size() == 10);

    const CommandResult whole =
        run_cli("batch " + shell_quote(dir + "/clips") + kSynthesis + " --out-dir " + shell_quote(dir + "/whole"));
    INFO(whole.out << whole.err);
    REQUIRE(whole.exit_code == 0);
    const std::map<std::string, std::string> expected = files_in(dir + "/whole");
    REQUIRE(expected.size() == 10);
    CHECK(expected.count("07_03.bvh") == 1);
    CHECK(expected.count("07_03-2.bvh") == 1);

    // The shards get the clips as files, in reverse order (as another shell's glob might give
    // them), all writing into one folder as machines sharing a disk would.
    const auto run_shards = [&](const std::vector<std::string>& clip_files, const std::string& flags) {
        std::string files;
        for (auto it = clip_files.rbegin(); it != clip_files.rend(); ++it) files += " " + shell_quote(*it);
        return run_command("parallel --will-cite --halt never -j 4 " + shell_quote(MOTEX_CLI_PATH) + " batch" + files +
                           kSynthesis + flags + " --shard {}/4 --out-dir " + shell_quote(dir + "/sharded") +
                           " --report-csv " + shell_quote(dir + "/shard-{}.csv") + " ::: 1 2 3 4");
    };
    const CommandResult sharded = run_shards(clips, "");
    INFO(sharded.out << sharded.err);
    REQUIRE(sharded.exit_code == 0);  // parallel's exit code is the number of shards that failed

    // The union is the whole batch: same names, same bytes, no temporary file left.
    const std::map<std::string, std::string> union_of_shards = files_in(dir + "/sharded");
    CHECK(union_of_shards.size() == expected.size());
    for (const auto& [name, bytes] : expected) {
        INFO(name);
        REQUIRE(union_of_shards.count(name) == 1);
        CHECK(union_of_shards.at(name) == bytes);
    }

    // Each clip was synthesized by exactly one shard, and the work is spread over the shards.
    std::map<std::string, int> times_written;
    std::set<std::string> files_done;
    std::vector<std::size_t> shares;
    std::map<std::string, int> shard_of_output;
    for (int k = 1; k <= 4; ++k) {
        const std::vector<ReportRow> rows = report_rows(dir + "/shard-" + std::to_string(k) + ".csv");
        shares.push_back(rows.size());
        for (const ReportRow& row : rows) {
            shard_of_output[row.output] = k;
            CHECK(row.status == "ok");
            ++times_written[fs::path(row.output).filename().string()];
            files_done.insert(row.file);
        }
        CHECK(sharded.out.find("batch: shard " + std::to_string(k) + "/4 takes ") != std::string::npos);
    }
    CHECK(times_written.size() == expected.size());
    for (const auto& [name, times] : times_written) {
        INFO(name);
        CHECK(times == 1);
    }
    CHECK(files_done == std::set<std::string>(clips.begin(), clips.end()));
    // The split is a fixed function of the output names, the same on every machine.
    CHECK(shares == std::vector<std::size_t>{4, 1, 2, 3});

    // The library grows by a clip and the shards run again with --resume: each finds the
    // outputs it wrote before (no clip moved to another shard), and one of them does the new one.
    const std::string new_clip = dir + "/clips/bvh/09_12.bvh";
    link(mocap("cmu-bvh/motion-viewer/09_12.bvh"), new_clip);
    std::vector<std::string> grown_library = clips;
    grown_library.push_back(new_clip);
    const CommandResult grown = run_shards(grown_library, " --resume");
    INFO(grown.out << grown.err);
    REQUIRE(grown.exit_code == 0);
    int new_clip_done = 0;
    for (int k = 1; k <= 4; ++k)
        for (const ReportRow& row : report_rows(dir + "/shard-" + std::to_string(k) + ".csv")) {
            INFO(row.output);
            if (row.file == new_clip) {
                CHECK(row.status == "ok");
                ++new_clip_done;
            } else {
                CHECK(row.status == "skipped");
                CHECK(shard_of_output[row.output] == k);
            }
        }
    CHECK(new_clip_done == 1);
}

TEST_CASE("batch --resume redoes only the missing output; a stale temporary file does not count as done",
          "[cli][batch][resume]") {
    const std::string dir = scratch_dir("cli-batch-resume");
    const std::string clips = dir + "/clips", out = dir + "/out", csv = dir + "/report.csv";
    for (const char* take : {"07_01", "07_03", "07_05", "09_06"})
        link(mocap(std::string("cmu-bvh/motion-viewer/") + take + ".bvh"), clips + "/" + take + ".bvh");
    const std::string batch = "batch " + shell_quote(clips) + kSynthesis + " --out-dir " + shell_quote(out) +
                              " --report-csv " + shell_quote(csv);
    const CommandResult first = run_cli(batch);
    INFO(first.out << first.err);
    REQUIRE(first.exit_code == 0);
    const std::map<std::string, std::string> complete = files_in(out);
    REQUIRE(complete.size() == 4);
    std::map<std::string, fs::file_time_type> written_at;
    for (const auto& [name, bytes] : complete) written_at[name] = fs::last_write_time(out + "/" + name);

    // A run killed while saving 07_05: its output is gone and half of it sits in the temporary
    // file of a writer that no longer runs (a shell that has exited).
    const std::string redone = "07_05.bvh";
    fs::remove(out + "/" + redone);
    const std::string dead_pid = lines_of(run_command("sh -c 'echo $$'").out).at(0);
    const std::string stale = out + "/." + redone + ".tmp-" + dead_pid + "-Xk3bQz";
    const std::string& bytes = complete.at(redone);
    REQUIRE(write_file_atomic(stale, bytes.substr(0, bytes.size() / 2)));

    const CommandResult resumed = run_cli(batch + " --resume");
    INFO(resumed.out << resumed.err);
    REQUIRE(resumed.exit_code == 0);
    CHECK(resumed.out.find("batch: 4 clip(s), 1 ok, 0 failed, 3 skipped (already written)") != std::string::npos);
    CHECK(resumed.out.find("wrote " + out + "/" + redone + ":") != std::string::npos);
    for (const ReportRow& row : report_rows(csv)) {
        INFO(row.file);
        const std::string name = fs::path(row.output).filename().string();
        CHECK(row.status == (name == redone ? "ok" : "skipped"));
    }
    // The same bytes as before, the others untouched, and the stale temporary file cleaned up.
    CHECK(files_in(out) == complete);
    for (const auto& [name, time] : written_at)
        if (name != redone) CHECK(fs::last_write_time(out + "/" + name) == time);
    CHECK_FALSE(fs::exists(stale));

    // Once everything is written, a resume does nothing and succeeds.
    const CommandResult again = run_cli(batch + " --resume");
    CHECK(again.exit_code == 0);
    CHECK(again.out.find("batch: 4 clip(s), 0 ok, 0 failed, 4 skipped (already written)") != std::string::npos);
}

TEST_CASE("batch --shard: each of 3 shards of one clip exits 0, only one writes it", "[cli][batch][shard]") {
    const std::string dir = scratch_dir("cli-batch-shard-one");
    const std::string walk = shell_quote(mocap("cmu-bvh/motion-viewer/07_05.bvh"));
    int writers = 0;
    for (int k = 1; k <= 3; ++k) {
        const CommandResult r = run_cli("batch " + walk + kSynthesis + " --shard " + std::to_string(k) +
                                        "/3 --out-dir " + shell_quote(dir + "/out"));
        INFO(r.out << r.err);
        CHECK(r.exit_code == 0);
        const bool took = r.out.find("takes 1 of the 1 clip(s)") != std::string::npos;
        CHECK((took || r.out.find("takes 0 of the 1 clip(s)") != std::string::npos));
        writers += took ? 1 : 0;
    }
    CHECK(writers == 1);
    CHECK(files_in(dir + "/out").size() == 1);
}

TEST_CASE("batch --shard: values that are not K/N with 1 <= K <= N exit 2 and say what was expected",
          "[cli][batch][shard][invalid]") {
    const std::string dir = scratch_dir("cli-batch-shard-invalid");
    const std::string walk = shell_quote(mocap("cmu-bvh/motion-viewer/07_05.bvh"));
    for (const std::string bad : {"5/4", "0/4", "1/0", "4", "a/4", "-1/4", "1/4/2", "2 /4", "/", "10000000000/2"}) {
        INFO(bad);
        const CommandResult r =
            run_cli("batch " + walk + " --shard " + shell_quote(bad) + " --out-dir " + shell_quote(dir + "/out"));
        CHECK(r.exit_code == 2);
        CHECK(r.err == "motex-cli batch: error: --shard: expected K/N with 1 <= K <= N, got '" + bad + "'\n");
    }
    CHECK_FALSE(fs::exists(dir + "/out"));
}
