#include "app/model/project_file.h"

#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/io/atomic_file.h"
#include "core/io/json_limits.h"
#include "core/io/text_scanner.h"
#include "core/synth/settings_json.h"

namespace motex::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr size_t kMaxProjectBytes = size_t(64) << 20;
constexpr int kMaxFrame = std::numeric_limits<int>::max() / 2;

fs::path folder_of(const std::string& file) { return fs::path(normalized_path(file)).parent_path(); }

// Relative to `folder` when that is a plain path down or up the same tree, else absolute.
std::string stored_path(const std::string& clip, const fs::path& folder) {
    const fs::path relative = fs::path(clip).lexically_relative(folder);
    return relative.empty() ? clip : relative.generic_string();
}

std::string resolved_path(const std::string& stored, const fs::path& folder) {
    const fs::path p(stored);
    return lexically_normal_path(p.is_absolute() ? p : folder / p);
}

// Every parameter of the table; the stride boundaries are each clip's marks, stored there.
json project_settings_json(const SynthesisSettings& s) {
    json out = motex::settings_json(s);
    out.erase("boundaries");
    return out;
}

// Reads the fields of one JSON object, remembering the first thing that was wrong.
class Reader {
public:
    explicit Reader(std::string file) : m_file(std::move(file)) {}

    bool failed() const { return !m_problem.empty(); }
    Error error() const { return make_error(m_file, m_problem); }
    void fail(const std::string& problem) {
        if (m_problem.empty()) m_problem = problem;
    }

    const json* field(const json& object, const char* key, const std::string& where, bool required = true) {
        const auto it = object.find(key);
        if (it != object.end()) return &*it;
        if (required) fail("expected a field \"" + std::string(key) + "\" in " + where);
        return nullptr;
    }

    int integer(const json& value, const std::string& what, long long min, long long max) {
        if (!value.is_number_integer() || value.get<long long>() < min || value.get<long long>() > max) {
            fail("expected " + what + " to be a whole number between " + std::to_string(min) + " and " +
                 std::to_string(max) + ", got " + value.dump());
            return int(min);
        }
        return int(value.get<long long>());
    }

    bool boolean(const json& value, const std::string& what) {
        if (!value.is_boolean()) fail("expected " + what + " to be true or false, got " + value.dump());
        return value.is_boolean() && value.get<bool>();
    }

    std::string string(const json& value, const std::string& what) {
        if (!value.is_string()) {
            fail("expected " + what + " to be a string, got " + value.dump());
            return {};
        }
        return value.get<std::string>();
    }

    std::vector<int> frames(const json& value, const std::string& what) {
        std::vector<int> out;
        if (!value.is_array()) {
            fail("expected " + what + " to be an array of frame numbers");
            return out;
        }
        for (size_t i = 0; i < value.size() && !failed(); ++i) {
            out.push_back(integer(value[i], what + "[" + std::to_string(i) + "]", 0, kMaxFrame));
            if (out.size() > 1 && out[out.size() - 2] >= out.back())
                fail("expected " + what + " in ascending order without repeats, got " +
                     std::to_string(out[out.size() - 2]) + " before " + std::to_string(out.back()));
        }
        return out;
    }

private:
    std::string m_file;
    std::string m_problem;
};

ClipState read_clip(Reader& r, const json& value, size_t index, const fs::path& folder) {
    const std::string where = "clips[" + std::to_string(index) + "]";
    ClipState clip;
    if (!value.is_object()) {
        r.fail("expected " + where + " to be an object with a \"path\"");
        return clip;
    }
    if (const json* path = r.field(value, "path", where)) {
        clip.path = r.string(*path, where + ".path");
        if (!r.failed() && clip.path.empty()) r.fail("expected " + where + ".path to name a motion file, got \"\"");
        clip.path = resolved_path(clip.path, folder);
    }
    if (const json* marks = r.field(value, "marks", where, false)) clip.marks = r.frames(*marks, where + ".marks");
    if (const json* trim = r.field(value, "trim", where, false)) {
        if (!trim->is_array() || trim->size() != 2) {
            r.fail("expected " + where + ".trim to be [first, last] (last -1 = to the end)");
        } else {
            clip.trim_first = r.integer((*trim)[0], where + ".trim[0]", 0, kMaxFrame);
            clip.trim_last = r.integer((*trim)[1], where + ".trim[1]", -1, kMaxFrame);
            if (!r.failed() && clip.trim_last >= 0 && clip.trim_last < clip.trim_first)
                r.fail("expected " + where + ".trim first <= last, got [" + std::to_string(clip.trim_first) + ", " +
                       std::to_string(clip.trim_last) + "]");
        }
    }
    return clip;
}

// Each parameter through the table's checks, so a project accepts what `set` accepts. Files
// before the table spelled pca_coefficients "pca"; the table reads that as an alias.
void read_settings(Reader& r, const json& value, SynthesisSettings& settings) {
    if (!value.is_object()) {
        r.fail("expected \"synthesis\" to be an object of parameters");
        return;
    }
    for (const auto& [key, item] : value.items()) {
        if (Status set = set_parameter_json(settings, key, item); !set) {
            r.fail(set.error().message + " (in \"synthesis\")");
            return;
        }
    }
}

}  // namespace

std::string project_json(const DocumentState& state, const std::string& path, const std::string& autosave_of) {
    const fs::path folder = folder_of(path);
    json clips = json::array();
    for (const ClipState& clip : state.clips)
        clips.push_back({{"path", stored_path(clip.path, folder)},
                         {"marks", clip.marks},
                         {"trim", json::array({clip.trim_first, clip.trim_last})}});
    json root{{"format", "motex-project"}, {"version", kProjectVersion},
              {"current", state.current},  {"in_place", state.in_place},
              {"clips", std::move(clips)}, {"synthesis", project_settings_json(state.synthesis)}};
    if (!autosave_of.empty()) root["autosave_of"] = autosave_of;
    return root.dump(2) + "\n";
}

Result<ProjectFile> parse_project(std::string_view text, const std::string& path) {
    if (const std::optional<size_t> at = json_too_deep_at(text)) {
        const TextLocation where = location_of(text, *at);
        return make_error(path,
                          "expected a project file nested at most " + std::to_string(kMaxJsonDepth) + " levels deep",
                          where.line, where.column);
    }
    json root;
    try {
        root = json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        const TextLocation where = location_of(text, e.byte > 0 ? e.byte - 1 : 0);
        return make_error(path, "expected a JSON project file: " + std::string(e.what()), where.line, where.column);
    } catch (const json::exception& e) {  // a number too large for a double (out_of_range.406), ...
        return make_error(path, "expected a JSON project file: " + std::string(e.what()));
    }
    Reader r(path);
    if (!root.is_object())
        return make_error(path, "expected a JSON object (a motex project), got " + std::string(root.type_name()));
    if (const json* format = r.field(root, "format", "the project");
        format && (!format->is_string() || *format != "motex-project"))
        r.fail("expected \"format\": \"motex-project\", got " + format->dump());
    if (const json* version = r.field(root, "version", "the project"); version && !r.failed())
        r.integer(*version, "version", kProjectVersion, kProjectVersion);
    if (r.failed()) return r.error();

    ProjectFile project;
    const fs::path folder = folder_of(path);
    if (const json* clips = r.field(root, "clips", "the project")) {
        if (!clips->is_array())
            r.fail("expected \"clips\" to be an array");
        else
            for (size_t i = 0; i < clips->size() && !r.failed(); ++i)
                project.state.clips.push_back(read_clip(r, (*clips)[i], i, folder));
    }
    const int clip_count = int(project.state.clips.size());
    if (const json* current = r.field(root, "current", "the project", false); current && !r.failed())
        project.state.current = r.integer(*current, "current (a clip index)", clip_count > 0 ? 0 : -1, clip_count - 1);
    else if (!current)
        project.state.current = clip_count > 0 ? 0 : -1;
    if (const json* in_place = r.field(root, "in_place", "the project", false); in_place && !r.failed())
        project.state.in_place = r.boolean(*in_place, "in_place");
    if (const json* settings = r.field(root, "synthesis", "the project", false); settings && !r.failed())
        read_settings(r, *settings, project.state.synthesis);
    if (const json* of = r.field(root, "autosave_of", "the project", false); of && !r.failed())
        project.autosave_of = r.string(*of, "autosave_of");
    if (r.failed()) return r.error();
    for (size_t i = 0; i < project.state.clips.size(); ++i)
        for (size_t j = 0; j < i; ++j)
            if (project.state.clips[i].path == project.state.clips[j].path)
                return make_error(path, "expected each clip once, got " + project.state.clips[i].path + " twice");
    return project;
}

Status save_project(const DocumentState& state, const std::string& path, const std::string& autosave_of) {
    return write_file_atomic(path, project_json(state, path, autosave_of));
}

Result<ProjectFile> load_project(const std::string& path) {
    std::string text;
    if (Status read = read_text_file(path, text, kMaxProjectBytes); !read) return read.error();
    return parse_project(text, path);
}

}  // namespace motex::app
