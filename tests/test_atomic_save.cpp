// No lost work: a writer SIGKILLed at random moments in the middle of many saves always
// leaves the target as the old or the new complete file, and the temp files killed writers
// leave behind are cleaned up by the next save (core/io/atomic_file.h).
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <thread>

#include "core/io/atomic_file.h"
#include "core/io/motion_file.h"
#include "support.h"

extern char** environ;

using namespace motex;
using namespace motex::test;
namespace fs = std::filesystem;

namespace {

// Temp files of `target` in its folder (".NAME.tmp-PID-XXXXXX").
int temp_files_of(const std::string& target) {
    const std::string prefix = "." + fs::path(target).filename().string() + ".tmp-";
    int count = 0;
    for (const fs::directory_entry& entry : fs::directory_iterator(fs::path(target).parent_path()))
        count += entry.path().filename().string().rfind(prefix, 0) == 0 ? 1 : 0;
    return count;
}

// A running save_loop whose stdout we read.
struct Victim {
    pid_t pid = -1;
    int out = -1;
};

Victim start_save_loop(const std::vector<std::string>& arguments) {
    int pipe_fds[2];
    REQUIRE(::pipe(pipe_fds) == 0);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
    std::vector<std::string> words = {MOTEX_SAVE_LOOP_PATH};
    words.insert(words.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    Victim victim;
    const int spawned = posix_spawn(&victim.pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(pipe_fds[1]);
    REQUIRE(spawned == 0);
    victim.out = pipe_fds[0];
    return victim;
}

// Reads the victim's stdout until it says "ready" (or closes it). False when it never did.
bool wait_until_ready(const Victim& victim) {
    std::string said;
    char c = 0;
    while (said.find("ready\n") == std::string::npos && ::read(victim.out, &c, 1) == 1) said += c;
    return said.find("ready\n") != std::string::npos;
}

// Waits for the victim; true when it died of SIGKILL (and not, say, of a failed save).
bool reap_killed(const Victim& victim) {
    int status = 0;
    ::waitpid(victim.pid, &status, 0);
    ::close(victim.out);
    return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

double seconds_to_save(const Motion& motion, const std::string& path) {
    const auto start = std::chrono::steady_clock::now();
    REQUIRE(save_motion(motion, path));
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct KillTally {
    int kills = 0;
    int killed_by_signal = 0;
    int was_a = 0;
    int was_b = 0;
    int torn = 0;  // neither A nor B: lost work
    int parse_failures = 0;
    int mid_save = 0;  // kills that caught a save between mkstemp and rename
    int most_temps = 0;
};

// Kills save_loop `kills` times at random moments while it alternates A and B into `target`.
KillTally kill_many_saves(const std::string& target, const std::string& a_source, const std::string& b_source,
                          const std::string& a_bytes, const std::string& b_bytes, int a_frames, int b_frames,
                          double save_seconds, int kills) {
    std::mt19937 random(12345);
    // A window of a few whole saves, so that kills land at every point of a save.
    const int window_us = std::max(1000, static_cast<int>(save_seconds * 5e6));
    std::uniform_int_distribution<int> delay_us(0, window_us);
    KillTally tally;
    for (int k = 0; k < kills; ++k) {
        const Victim victim = start_save_loop({target, a_source, b_source});
        const bool ready = wait_until_ready(victim);
        if (ready) std::this_thread::sleep_for(std::chrono::microseconds(delay_us(random)));
        ::kill(victim.pid, SIGKILL);
        tally.killed_by_signal += reap_killed(victim) && ready ? 1 : 0;
        ++tally.kills;
        const std::string bytes = read_file(target);
        if (bytes == a_bytes)
            ++tally.was_a;
        else if (bytes == b_bytes)
            ++tally.was_b;
        else
            ++tally.torn;
        const int temps = temp_files_of(target);
        tally.mid_save += temps > 0 ? 1 : 0;
        tally.most_temps = std::max(tally.most_temps, temps);
        if (k % 10 == 0) {
            Result<Motion> back = load_motion(target, LoadOptions{"", 120.0});
            const bool parses = back && (back->frame_count() == a_frames || back->frame_count() == b_frames);
            tally.parse_failures += parses ? 0 : 1;
        }
    }
    return tally;
}

// `mid_save_share`: the share of kills that must catch a temporary file on disk.
void check_no_lost_work(const std::string& extension, int kills, int mid_save_share) {
    const std::string dir = scratch_dir("atomic-save-" + extension);
    // A and B: two real clips as motex writes them, so a save reproduces them byte for byte.
    Result<Motion> a = load_motion(mocap("cmu-bvh/motion-viewer/07_03.bvh"));
    Result<Motion> b = load_motion(mocap("cmu-bvh/motion-viewer/07_05.bvh"));
    REQUIRE(a);
    REQUIRE(b);
    const std::string a_source = dir + "/a.bvh", b_source = dir + "/b.bvh";
    REQUIRE(save_motion(*a, a_source));
    REQUIRE(save_motion(*b, b_source));
    const std::string a_copy = dir + "/a." + extension, b_copy = dir + "/b." + extension;
    const double save_seconds = std::max(seconds_to_save(*a, a_copy), seconds_to_save(*b, b_copy));
    const std::string a_bytes = read_file(a_copy), b_bytes = read_file(b_copy);
    REQUIRE(a_bytes.size() > 100000);
    REQUIRE(b_bytes.size() > a_bytes.size());

    const std::string target = dir + "/target." + extension;
    REQUIRE(save_motion(*a, target));
    const KillTally tally = kill_many_saves(target, a_source, b_source, a_bytes, b_bytes, a->frame_count(),
                                            b->frame_count(), save_seconds, kills);
    std::printf("%s: %d kills, save %.1f ms: A %d, B %d, torn %d, unparsable %d, mid-save %d, most temps %d\n",
                extension.c_str(), tally.kills, save_seconds * 1e3, tally.was_a, tally.was_b, tally.torn,
                tally.parse_failures, tally.mid_save, tally.most_temps);
    INFO("save " << save_seconds * 1e3 << " ms; A " << tally.was_a << ", B " << tally.was_b << ", torn " << tally.torn
                 << ", mid-save kills " << tally.mid_save << ", most temps " << tally.most_temps);
    CHECK(tally.killed_by_signal == kills);
    CHECK(tally.torn == 0);
    CHECK(tally.parse_failures == 0);
    // The kills really landed in the middle of saves, and on both versions.
    CHECK(tally.was_a >= kills / 10);
    CHECK(tally.was_b >= kills / 10);
    if (mid_save_share > 0) CHECK(tally.mid_save >= kills / mid_save_share);
    // Each new writer cleans what the killed ones left: at most its own and one it had not
    // reached yet.
    CHECK(tally.most_temps <= 2);

    // One clean save by a fresh process leaves no temp file at all.
    const Victim once = start_save_loop({target, a_source, b_source, "--once"});
    int status = 0;
    ::waitpid(once.pid, &status, 0);
    ::close(once.out);
    CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 0));
    CHECK(read_file(target) == a_bytes);
    CHECK(temp_files_of(target) == 0);
}

pid_t a_finished_process() {
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    ::waitpid(child, nullptr, 0);
    return child;
}

}  // namespace

TEST_CASE("SIGKILL in the middle of 200 BVH saves: the file is always the old or the new one", "[atomic][kill]") {
    check_no_lost_work("bvh", 200, 20);
}

TEST_CASE("SIGKILL in the middle of 60 GLB saves: the file is always the old or the new one", "[atomic][kill]") {
    // A GLB is encoded in memory first: its temporary file lives only for the last write of a
    // 30 ms save, so how many of 60 kills catch it is luck (1 of 60 under the sanitizers). The
    // BVH case shows kills landing mid-save; this one checks the file is never torn.
    check_no_lost_work("glb", 60, 0);
}

TEST_CASE("the next save removes temp files of dead writers and keeps those of live ones", "[atomic]") {
    const std::string dir = scratch_dir("atomic-save-stale");
    const std::string target = dir + "/walk.bvh";
    Result<Motion> walk = load_motion(mocap("cmu-bvh/motion-viewer/07_05.bvh"));
    REQUIRE(walk);
    REQUIRE(save_motion(*walk, dir + "/source.bvh"));
    const std::string dead = dir + "/.walk.bvh.tmp-" + std::to_string(a_finished_process()) + "-Ab12Cd";
    const std::string live = dir + "/.walk.bvh.tmp-" + std::to_string(::getpid()) + "-Ef34Gh";
    const std::string other = dir + "/.other.bvh.tmp-" + std::to_string(a_finished_process()) + "-Ij56Kl";
    const std::string not_ours = dir + "/.walk.bvh.tmp-notapid";
    for (const std::string& path : {dead, live, other, not_ours}) REQUIRE(write_file_atomic(path, "half a file"));

    const Victim once = start_save_loop({target, dir + "/source.bvh", dir + "/source.bvh", "--once"});
    ::waitpid(once.pid, nullptr, 0);
    ::close(once.out);
    CHECK(read_file(target) == read_file(dir + "/source.bvh"));
    CHECK_FALSE(fs::exists(dead));
    CHECK(fs::exists(live));      // its writer may still be writing it
    CHECK(fs::exists(other));     // another file's temp: that file's next save cleans it
    CHECK(fs::exists(not_ours));  // not a name we make
}

TEST_CASE("a save that cannot happen fails with the path and leaves the old file and no temp", "[atomic][invalid]") {
    const std::string dir = scratch_dir("atomic-save-invalid");
    SECTION("the folder does not exist") {
        const Status saved = write_file_atomic(dir + "/missing/walk.bvh", "x");
        REQUIRE_FALSE(saved);
        CHECK(saved.error().file == dir + "/missing/walk.bvh");
        CHECK(saved.error().message.find("temporary file") != std::string::npos);
    }
    SECTION("the target is a folder") {
        fs::create_directories(dir + "/walk.bvh/inside");
        const Status saved = write_file_atomic(dir + "/walk.bvh", "x");
        REQUIRE_FALSE(saved);
        CHECK(saved.error().message.find("cannot replace") != std::string::npos);
        CHECK(fs::exists(dir + "/walk.bvh/inside"));
        CHECK(temp_files_of(dir + "/walk.bvh") == 0);
    }
}
