// Crash recovery end to end: an app session is SIGKILLed from outside after scripted edits
// reached its autosave; the next start without --recover keeps (offers) the autosave
// untouched, and the next start with --recover restores the marks, trims and parameters.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "app/app_test_support.h"
#include "core/io/atomic_file.h"

extern char** environ;

using namespace motex;
using namespace motex::test;
namespace fs = std::filesystem;

namespace {

const std::string kWalk = mocap("cmu-bvh/motion-viewer/07_05.bvh");

std::string quoted(const std::string& path) { return "\"" + path + "\""; }

// The app's command line as run_app builds it, for a process we start and kill ourselves:
// the app itself (not xvfb-run) writes its pid to `pid_file` and becomes the process we kill.
std::string app_command_line(const std::string& arguments, const std::string& state_home, const std::string& pid_file) {
    const std::string app =
        "echo $$ >" + shell_quote(pid_file) + "; exec " + shell_quote(MOTEX_APP_PATH) + " " + arguments;
    return app_sanitizer_environment() + "XDG_STATE_HOME=" + shell_quote(state_home) + " " + virtual_display_prefix() +
           "sh -c " + shell_quote(app) + " >/dev/null 2>&1 </dev/null";
}

pid_t spawn_shell(const std::string& command_line) {
    const std::string shell = "/bin/sh", flag = "-c";
    std::vector<char*> argv = {const_cast<char*>(shell.c_str()), const_cast<char*>(flag.c_str()),
                               const_cast<char*>(command_line.c_str()), nullptr};
    pid_t pid = -1;
    REQUIRE(posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) == 0);
    return pid;
}

// Waits up to `seconds` for `ready()`, checking every 50 ms.
template <class Ready>
bool wait_for(double seconds, Ready ready) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < deadline) {
        if (ready()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return ready();
}

pid_t pid_in(const std::string& pid_file) {
    const std::string text = read_file(pid_file);
    return text.empty() || text.back() != '\n' ? 0 : static_cast<pid_t>(std::atol(text.c_str()));
}

// The autosave, parsed, once it holds `final_method`, or null.
nlohmann::json autosave_with(const std::string& path, const std::string& final_method) {
    const nlohmann::json json = nlohmann::json::parse(read_file(path), nullptr, false);
    if (json.is_discarded() || !json.contains("synthesis")) return nullptr;
    const nlohmann::json& synthesis = json["synthesis"];
    return synthesis.value("method", "") == final_method && synthesis.value("frames", 0) == 200000 ? json : nullptr;
}

struct Killed {
    bool autosaved = false;  // the autosave held the last edit before the kill
    bool killed = false;     // the app died of our SIGKILL
};

// Runs `script` in the app, waits for its autosave to hold the last edit, then SIGKILLs it
// while it is busy in a long synthesis (so the kill, not the script, ends it).
Killed run_and_kill(const std::string& dir, const std::string& script) {
    const std::string pid_file = dir + "/app.pid";
    const pid_t shell = spawn_shell(app_command_line("--script " + shell_quote(script) +
                                                         " --size 640x400 "
                                                         "--autosave-interval 0",
                                                     dir + "/state", pid_file));
    const std::string autosave = dir + "/state/motex/autosave.motex.json";
    Killed result;
    result.autosaved =
        wait_for(120.0, [&] { return pid_in(pid_file) > 0 && !autosave_with(autosave, "pixel").is_null(); });
    const pid_t app = pid_in(pid_file);
    if (app > 0) ::kill(app, SIGKILL);
    int status = 0;
    ::waitpid(shell, &status, 0);
    // xvfb-run passes on its command's status: 128 + 9 from sh -c for a SIGKILLed app
    // (or a direct signal status without xvfb-run).
    result.killed = (WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGKILL) ||
                    (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    return result;
}

}  // namespace

TEST_CASE("an app SIGKILLed after autosaving edits is recovered with its marks, trim and parameters",
          "[app][recovery]") {
    const std::string dir = scratch_dir("app-recovery");
    const std::string autosave = dir + "/state/motex/autosave.motex.json";
    const std::string script = dir + "/edit.script";
    // The last edits make the synthesis long (200000 pixel frames), so the kill lands while
    // the app is busy, after the autosave of every edit.
    REQUIRE(write_file_atomic(script, "open " + quoted(kWalk) +
                                          "\n"
                                          "add-mark 100\n"
                                          "add-mark 230\n"
                                          "add-mark 360\n"
                                          "move-mark 230 225\n"
                                          "trim 12 480\n"
                                          "in-place on\n"
                                          "set overlap 30\n"
                                          "set seed 7\n"
                                          "set frames 200000\n"
                                          "set method pixel\n"
                                          "synthesize\n"
                                          "save-project " +
                                          quoted(dir + "/never.motex.json") + "\n"));
    const Killed killed = run_and_kill(dir, script);
    CHECK(killed.autosaved);
    CHECK(killed.killed);
    REQUIRE(fs::exists(autosave));
    CHECK_FALSE(fs::exists(dir + "/never.motex.json"));
    const std::string autosaved = read_file(autosave);

    SECTION("a start without --recover keeps the autosave as it was, for the next start") {
        const CommandResult fresh = run_app("--script " + shell_quote(dir + "/fresh.script") + " --size 640x400",
                                            "XDG_STATE_HOME=" + shell_quote(dir + "/state") + " ");
        // The script file does not exist: the session fails at once and must not touch the autosave.
        CHECK(fresh.exit_code == 1);
        // A session that does not edit. (One that opens a clip and edits currently overwrites the
        // crash's autosave and its clean exit deletes it: reported, app/model/autosave.cpp.)
        REQUIRE(write_file_atomic(dir + "/fresh.script", "assert-marks none\nassert-clean\n"));
        const CommandResult other = run_app("--script " + shell_quote(dir + "/fresh.script") +
                                                " --size 640x400 "
                                                "--autosave-interval 3600",
                                            "XDG_STATE_HOME=" + shell_quote(dir + "/state") + " ");
        INFO(other.out << other.err);
        CHECK(other.exit_code == 0);
        CHECK(read_file(autosave) == autosaved);

        // The interactive app offers it (a question, no autosave of its own meanwhile) until
        // it is killed: the file is still the crash's.
        const std::string interactive =
            "timeout -s KILL 8 " + shell_quote(MOTEX_APP_PATH) + " --autosave-interval 0 " + shell_quote(kWalk);
        const CommandResult offered = run_command(
#ifdef MOTEX_SANITIZED
            "ASAN_OPTIONS=detect_leaks=0 "
#endif
            "XDG_STATE_HOME=" +
            shell_quote(dir + "/state") + " " +
            ((std::getenv("DISPLAY") == nullptr || *std::getenv("DISPLAY") == '\0')
                 ? "xvfb-run -a -s " + shell_quote("-screen 0 1280x800x24") + " "
                 : std::string()) +
            interactive);
        INFO(offered.out << offered.err);
        CHECK(offered.exit_code == 128 + SIGKILL);  // it ran until the kill
        CHECK(read_file(autosave) == autosaved);
    }

    SECTION("--recover restores every edit, unsaved, and the clean exit removes the autosave") {
        const std::string project = dir + "/recovered.motex.json";
        REQUIRE(write_file_atomic(dir + "/recover.script",
                                  "assert-marks 100,225,360\n"
                                  "assert-dirty\n"
                                  "save-project " +
                                      quoted(project) +
                                      "\n"
                                      "assert-clean\n"));
        const CommandResult recovered =
            run_app("--script " + shell_quote(dir + "/recover.script") + " --size 640x400 --recover",
                    "XDG_STATE_HOME=" + shell_quote(dir + "/state") + " ");
        INFO(recovered.out << recovered.err);
        CHECK(recovered.exit_code == 0);
        CHECK(recovered.out.find("recovered 1 clip(s)") != std::string::npos);
        const nlohmann::json json = nlohmann::json::parse(read_file(project), nullptr, false);
        REQUIRE(json.is_object());
        const nlohmann::json& clip = json.at("clips").at(0);
        CHECK(clip.at("marks").get<std::vector<int>>() == std::vector<int>{100, 225, 360});
        CHECK(clip.at("trim").get<std::vector<int>>() == std::vector<int>{12, 480});
        CHECK(fs::path(clip.at("path").get<std::string>()).filename() == "07_05.bvh");
        CHECK(json.at("in_place") == true);
        const nlohmann::json& synthesis = json.at("synthesis");
        CHECK(synthesis.at("method") == "pixel");
        CHECK(synthesis.at("overlap") == 30);
        CHECK(synthesis.at("seed") == 7);
        CHECK(synthesis.at("frames") == 200000);
        CHECK_FALSE(fs::exists(autosave));
    }
}
