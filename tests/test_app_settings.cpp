// The app's settings file (app/model/app_settings.h): round trip, the recent-files rules and
// bad files, which must be errors naming the file and never a crash.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>

#include "app/model/app_settings.h"
#include "app/model/document_state.h"
#include "core/io/atomic_file.h"
#include "support.h"

using namespace motex;
using namespace motex::app;
using namespace motex::test;

namespace {

// N real files in a scratch folder, so the existence check keeps them.
std::vector<std::string> make_files(const std::string& dir, int count) {
    std::vector<std::string> paths;
    for (int i = 0; i < count; ++i) {
        paths.push_back(dir + "/clip" + std::to_string(i) + ".bvh");
        REQUIRE(write_file_atomic(paths.back(), "x"));
    }
    return paths;
}

std::string file_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

std::vector<std::string> names(const std::vector<std::string>& paths) {
    std::vector<std::string> out;
    for (const std::string& p : paths) out.push_back(file_name(p));
    return out;
}

// Sets an environment variable for one scope.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const char* value) : m_name(name) {
        if (const char* old = std::getenv(name)) m_old = old;
        if (value)
            setenv(name, value, 1);
        else
            unsetenv(name);
    }
    ~ScopedEnv() {
        if (m_old)
            setenv(m_name, m_old->c_str(), 1);
        else
            unsetenv(m_name);
    }

private:
    const char* m_name;
    std::optional<std::string> m_old;
};

}  // namespace

TEST_CASE("settings survive a save and load unchanged", "[app-settings]") {
    const std::string dir = scratch_dir("app-settings-round-trip");
    const std::vector<std::string> files = make_files(dir, 3);
    AppSettings settings;
    for (const std::string& f : files) add_recent_file(settings, f);
    settings.window = {1600, 900, true, -20, 45};
    settings.panels = {{"history", true}, {"synthesis", false}};
    settings.last_folder = dir;
    const std::string path = dir + "/config/motex/settings.json";  // the folder is created
    REQUIRE(save_settings(settings, path));
    Result<AppSettings> loaded = load_settings(path);
    REQUIRE(loaded);
    CHECK(*loaded == settings);
    CHECK(names(loaded->recent_files) == std::vector<std::string>{"clip2.bvh", "clip1.bvh", "clip0.bvh"});
    CHECK(loaded->window.x == -20);
    CHECK(loaded->panels.at("synthesis") == false);
    // The same settings give the same bytes (the file does not churn between runs).
    CHECK(settings_json(*loaded) == read_file(path));

    SECTION("a window without a remembered position stays without one") {
        AppSettings unplaced;
        unplaced.window = {800, 600, false, 0, 0};
        REQUIRE(save_settings(unplaced, path));
        Result<AppSettings> back = load_settings(path);
        REQUIRE(back);
        CHECK_FALSE(back->window.has_position);
        CHECK(back->window.width == 800);
        CHECK(read_file(path).find("\"x\"") == std::string::npos);
    }
}

TEST_CASE("recent files: most recent first, no repeats, at most ten, missing files dropped", "[app-settings][recent]") {
    const std::string dir = scratch_dir("app-settings-recent");
    const std::vector<std::string> files = make_files(dir, 12);
    AppSettings settings;
    add_recent_file(settings, files[0]);
    add_recent_file(settings, files[1]);
    add_recent_file(settings, files[2]);
    CHECK(names(settings.recent_files) == std::vector<std::string>{"clip2.bvh", "clip1.bvh", "clip0.bvh"});

    // Re-opening moves it to the front; the same file by another spelling is the same entry.
    add_recent_file(settings, dir + "/sub/../clip0.bvh");
    CHECK(names(settings.recent_files) == std::vector<std::string>{"clip0.bvh", "clip2.bvh", "clip1.bvh"});
    CHECK(settings.recent_files.front() == normalized_path(files[0]));

    for (const std::string& f : files) add_recent_file(settings, f);
    REQUIRE(settings.recent_files.size() == kMaxRecentFiles);
    CHECK(file_name(settings.recent_files.front()) == "clip11.bvh");
    CHECK(file_name(settings.recent_files.back()) == "clip2.bvh");  // clip0 and clip1 fell off

    remove_recent_file(settings, files[5]);
    CHECK(settings.recent_files.size() == kMaxRecentFiles - 1);

    std::filesystem::remove(files[11]);
    std::filesystem::remove(files[3]);
    drop_missing_recent_files(settings);
    CHECK(names(settings.recent_files) == std::vector<std::string>{"clip10.bvh", "clip9.bvh", "clip8.bvh", "clip7.bvh",
                                                                   "clip6.bvh", "clip4.bvh", "clip2.bvh"});

    SECTION("a file listing more than ten, repeats and missing files loads cleaned") {
        std::string list;
        for (int i = 10; i >= 2; --i) list += "\"" + files[size_t(i)] + "\", ";
        list += "\"" + files[10] + "\", \"" + files[9] + "\", \"" + dir + "/gone.bvh\", \"" + files[2] + "\"";
        const std::string path = dir + "/settings.json";
        REQUIRE(write_file_atomic(
            path, "{\"format\": \"motex-settings\", \"version\": 1, \"recent_files\": [" + list + "]}"));
        Result<AppSettings> loaded = load_settings(path);
        REQUIRE(loaded);
        // Repeats keep their most recent place; clip3 is gone from disk, so is gone.bvh.
        CHECK(names(loaded->recent_files) == std::vector<std::string>{"clip10.bvh", "clip9.bvh", "clip8.bvh",
                                                                      "clip7.bvh", "clip6.bvh", "clip5.bvh",
                                                                      "clip4.bvh", "clip2.bvh"});
    }
}

TEST_CASE("the settings live under XDG_CONFIG_HOME, else ~/.config", "[app-settings]") {
    {
        ScopedEnv config("XDG_CONFIG_HOME", "/tmp/motex-config-test");
        CHECK(default_settings_path() == "/tmp/motex-config-test/motex/settings.json");
        CHECK(imgui_layout_path(default_settings_path()) == "/tmp/motex-config-test/motex/imgui.ini");
    }
    ScopedEnv config("XDG_CONFIG_HOME", "");
    ScopedEnv home("HOME", "/home/someone");
    CHECK(default_settings_path() == "/home/someone/.config/motex/settings.json");
}

TEST_CASE("a missing settings file gives the defaults", "[app-settings]") {
    const std::string dir = scratch_dir("app-settings-missing");
    Result<AppSettings> loaded = load_settings(dir + "/none/settings.json");
    REQUIRE(loaded);
    CHECK(*loaded == AppSettings{});
    CHECK(loaded->window.width == 1280);
}

TEST_CASE("bad settings files are errors naming the file and what was wrong", "[app-settings][invalid]") {
    const std::string file = "settings.json";
    const auto problem = [&](const std::string& text) {
        Result<AppSettings> parsed = parse_settings(text, file);
        REQUIRE_FALSE(parsed);
        CHECK(parsed.error().file == file);
        return parsed.error();
    };
    CHECK(problem("").message.find("expected a JSON settings file") == 0);
    const Error torn = problem("{\"format\": \"motex-settings\",\n \"version\": 1,\n \"recent_files\": [\"/a.bvh\"");
    CHECK(torn.line == 3);
    CHECK(problem("[1, 2]").message == "expected a JSON object (motex settings), got array");
    CHECK(problem("{\"version\": 1}").message == "expected \"format\": \"motex-settings\"");
    CHECK(problem("{\"format\": \"motex-project\", \"version\": 1}").message ==
          "expected \"format\": \"motex-settings\", got \"motex-project\"");
    CHECK(problem("{\"format\": \"motex-settings\"}").message == "expected a field \"version\": 1");
    CHECK(problem("{\"format\": \"motex-settings\", \"version\": 2}").message ==
          "expected version to be a whole number between 1 and 1, got 2");
    CHECK(problem("{\"format\": \"motex-settings\", \"version\": 1, \"recent_files\": \"/a.bvh\"}").message ==
          "expected \"recent_files\" to be an array of paths");
    CHECK(problem("{\"format\": \"motex-settings\", \"version\": 1, \"recent_files\": [\"/a.bvh\", 3]}").message ==
          "expected recent_files[1] to be a string, got 3");
    CHECK(problem("{\"format\": \"motex-settings\", \"version\": 1, \"recent_files\": [\"\"]}").message ==
          "expected recent_files[0] to name a file, got \"\"");
    CHECK(problem("{\"format\": \"motex-settings\", \"version\": 1, \"window\": {\"width\": 0, \"height\": 600}}")
              .message == "expected window.width to be a whole number between 100 and 16384, got 0");
    CHECK(problem("{\"format\": \"motex-settings\", \"version\": 1, \"window\": {\"width\": 1e12}}").message ==
          "expected window.width to be a whole number between 100 and 16384, got 1000000000000.0");
    CHECK(problem("{\"format\": \"motex-settings\", \"version\": 1, \"window\": {\"x\": 5}}").message ==
          "expected both window.x and window.y, or neither");
    CHECK(problem("{\"format\": \"motex-settings\", \"version\": 1, \"panels\": {\"history\": 1}}").message ==
          "expected panels.history to be true or false, got 1");
    CHECK(problem("{\"format\": \"motex-settings\", \"version\": 1, \"last_folder\": null}").message ==
          "expected last_folder to be a string, got null");

    SECTION("a bad file on disk is an error from load_settings too; a huge one is refused unread") {
        const std::string dir = scratch_dir("app-settings-bad");
        REQUIRE(write_file_atomic(dir + "/settings.json",
                                  "{\"format\": \"motex-settings\", \"version\": 1, \"window\": 7}"));
        Result<AppSettings> loaded = load_settings(dir + "/settings.json");
        REQUIRE_FALSE(loaded);
        CHECK(loaded.error().to_string() ==
              dir + "/settings.json: error: expected \"window\" to be an object with width and height");
        REQUIRE(write_file_atomic(dir + "/huge.json", std::string(size_t(3) << 20, ' ')));
        Result<AppSettings> huge = load_settings(dir + "/huge.json");
        CHECK_FALSE(huge);
        // A folder where the file should be.
        std::filesystem::create_directories(dir + "/folder.json");
        CHECK_FALSE(load_settings(dir + "/folder.json"));
    }
}
