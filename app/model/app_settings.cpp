#include "app/model/app_settings.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/model/document_state.h"
#include "core/io/atomic_file.h"
#include "core/io/text_scanner.h"

namespace motex::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A settings file is a few hundred bytes; anything far larger is not one.
constexpr size_t kMaxSettingsBytes = size_t(1) << 20;
constexpr int kMinWindowSide = 100;
constexpr int kMaxWindowSide = 16384;
constexpr int kMaxWindowOffset = 100000;

// Reads the fields, remembering the first thing that was wrong.
class Reader {
public:
    bool failed() const { return !m_problem.empty(); }
    const std::string& problem() const { return m_problem; }
    void fail(const std::string& problem) {
        if (m_problem.empty()) m_problem = problem;
    }

    int integer(const json& object, const char* key, const std::string& where, int min, int max, int fallback) {
        const auto it = object.find(key);
        if (it == object.end()) return fallback;
        if (!it->is_number_integer() || it->get<long long>() < min || it->get<long long>() > max) {
            fail("expected " + (where.empty() ? std::string(key) : where + "." + key) +
                 " to be a whole number between " + std::to_string(min) + " and " + std::to_string(max) + ", got " +
                 it->dump());
            return fallback;
        }
        return int(it->get<long long>());
    }

    std::string string(const json& value, const std::string& what) {
        if (value.is_string()) return value.get<std::string>();
        fail("expected " + what + " to be a string, got " + value.dump());
        return {};
    }

private:
    std::string m_problem;
};

void read_window(Reader& r, const json& value, WindowPlacement& window) {
    if (!value.is_object()) {
        r.fail("expected \"window\" to be an object with width and height");
        return;
    }
    window.width = r.integer(value, "width", "window", kMinWindowSide, kMaxWindowSide, window.width);
    window.height = r.integer(value, "height", "window", kMinWindowSide, kMaxWindowSide, window.height);
    const bool has_x = value.contains("x"), has_y = value.contains("y");
    if (has_x != has_y) r.fail("expected both window.x and window.y, or neither");
    window.has_position = has_x && has_y;
    window.x = r.integer(value, "x", "window", -kMaxWindowOffset, kMaxWindowOffset, 0);
    window.y = r.integer(value, "y", "window", -kMaxWindowOffset, kMaxWindowOffset, 0);
}

void read_recent(Reader& r, const json& value, AppSettings& settings) {
    if (!value.is_array()) {
        r.fail("expected \"recent_files\" to be an array of paths");
        return;
    }
    std::vector<std::string> read;
    for (size_t i = 0; i < value.size() && !r.failed(); ++i) {
        std::string path = r.string(value[i], "recent_files[" + std::to_string(i) + "]");
        if (!r.failed() && path.empty())
            r.fail("expected recent_files[" + std::to_string(i) + "] to name a file, got \"\"");
        read.push_back(std::move(path));
    }
    // Oldest first through add_recent_file, so the order, repeats and the limit follow one rule.
    for (auto it = read.rbegin(); it != read.rend(); ++it) add_recent_file(settings, *it);
}

void read_panels(Reader& r, const json& value, AppSettings& settings) {
    if (!value.is_object()) {
        r.fail("expected \"panels\" to be an object of panel names and true/false");
        return;
    }
    for (const auto& [name, shown] : value.items()) {
        if (!shown.is_boolean()) {
            r.fail("expected panels." + name + " to be true or false, got " + shown.dump());
            return;
        }
        settings.panels[name] = shown.get<bool>();
    }
}

}  // namespace

void add_recent_file(AppSettings& settings, const std::string& path) {
    const std::string normal = normalized_path(path);
    if (normal.empty()) return;
    std::vector<std::string>& recent = settings.recent_files;
    recent.erase(std::remove(recent.begin(), recent.end(), normal), recent.end());
    recent.insert(recent.begin(), normal);
    if (recent.size() > kMaxRecentFiles) recent.resize(kMaxRecentFiles);
}

void remove_recent_file(AppSettings& settings, const std::string& path) {
    std::vector<std::string>& recent = settings.recent_files;
    const std::string normal = normalized_path(path);
    recent.erase(std::remove(recent.begin(), recent.end(), normal), recent.end());
}

void drop_missing_recent_files(AppSettings& settings) {
    std::vector<std::string>& recent = settings.recent_files;
    recent.erase(std::remove_if(recent.begin(), recent.end(),
                                [](const std::string& path) {
                                    std::error_code ec;
                                    return !fs::is_regular_file(path, ec);
                                }),
                 recent.end());
}

std::string default_settings_path() {
    const char* config_home = std::getenv("XDG_CONFIG_HOME");
    const char* home = std::getenv("HOME");
    fs::path folder;
    if (config_home != nullptr && *config_home != '\0')
        folder = fs::path(config_home) / "motex";
    else if (home != nullptr && *home != '\0')
        folder = fs::path(home) / ".config" / "motex";
    else
        folder = fs::current_path();
    return (folder / "settings.json").string();
}

std::string imgui_layout_path(const std::string& settings_path) {
    return (fs::path(settings_path).parent_path() / "imgui.ini").string();
}

std::string settings_json(const AppSettings& settings) {
    json window{{"width", settings.window.width}, {"height", settings.window.height}};
    if (settings.window.has_position) {
        window["x"] = settings.window.x;
        window["y"] = settings.window.y;
    }
    json panels = json::object();
    for (const auto& [name, shown] : settings.panels) panels[name] = shown;
    const json root{
        {"format", "motex-settings"},  {"version", kSettingsVersion}, {"recent_files", settings.recent_files},
        {"window", std::move(window)}, {"panels", std::move(panels)}, {"last_folder", settings.last_folder}};
    return root.dump(2) + "\n";
}

Result<AppSettings> parse_settings(std::string_view text, const std::string& path) {
    json root;
    try {
        root = json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        const TextLocation where = location_of(text, e.byte > 0 ? e.byte - 1 : 0);
        return make_error(path, "expected a JSON settings file: " + std::string(e.what()), where.line, where.column);
    }
    if (!root.is_object())
        return make_error(path, "expected a JSON object (motex settings), got " + std::string(root.type_name()));
    const auto format = root.find("format");
    if (format == root.end() || !format->is_string() || *format != "motex-settings")
        return make_error(path, "expected \"format\": \"motex-settings\"" +
                                    (format == root.end() ? std::string() : ", got " + format->dump()));
    Reader r;
    AppSettings settings;
    if (r.integer(root, "version", "", kSettingsVersion, kSettingsVersion, -1) != kSettingsVersion && !r.failed())
        r.fail("expected a field \"version\": " + std::to_string(kSettingsVersion));
    if (const auto it = root.find("recent_files"); it != root.end() && !r.failed()) read_recent(r, *it, settings);
    if (const auto it = root.find("window"); it != root.end() && !r.failed()) read_window(r, *it, settings.window);
    if (const auto it = root.find("panels"); it != root.end() && !r.failed()) read_panels(r, *it, settings);
    if (const auto it = root.find("last_folder"); it != root.end() && !r.failed())
        settings.last_folder = r.string(*it, "last_folder");
    if (r.failed()) return make_error(path, r.problem());
    return settings;
}

Result<AppSettings> load_settings(const std::string& path) {
    std::error_code ec;
    if (!fs::exists(path, ec)) return AppSettings{};
    std::string text;
    if (Status read = read_text_file(path, text, kMaxSettingsBytes); !read) return read.error();
    Result<AppSettings> settings = parse_settings(text, path);
    if (settings) drop_missing_recent_files(*settings);
    return settings;
}

Status save_settings(const AppSettings& settings, const std::string& path) {
    std::error_code ec;
    const fs::path folder = fs::path(path).parent_path();
    if (!folder.empty()) fs::create_directories(folder, ec);
    return write_file_atomic(path, settings_json(settings));
}

}  // namespace motex::app
