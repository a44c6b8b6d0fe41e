#include "app/model/script.h"

#include <algorithm>
#include <filesystem>

#include "app/model/viewport_overlays.h"
#include "core/io/motion_file.h"
#include "core/io/text_scanner.h"
#include "core/synth/settings.h"
#include "core/words.h"

namespace motex::app {

namespace {

Error line_error(const std::string& file, const ScriptLine& line, const std::string& message) {
    return make_error(file, line.words.front() + ": " + message, line.line);
}

// An editor error without a file is about the request; one with a file names it.
std::string describe(const Error& error) { return error.file.empty() ? error.message : error.to_string(); }

bool parse_frame(const std::string& text, int& out) {
    long long value = 0;
    if (!parse_int(text, value) || value < -1000000000LL || value > 1000000000LL) return false;
    out = int(value);
    return true;
}

bool parse_frame_list(const std::string& text, std::vector<int>& out) {
    out.clear();
    if (text == "none") return true;
    size_t start = 0;
    while (start <= text.size()) {
        const size_t comma = std::min(text.find(',', start), text.size());
        if (out.size() > text.size()) return false;  // cannot happen; bounds the loop on any input
        int frame = 0;
        if (!parse_frame(text.substr(start, comma - start), frame)) return false;
        out.push_back(frame);
        start = comma + 1;
    }
    return true;
}

}  // namespace

struct ScriptContext {
    const std::string& file;
    const ScriptLine& line;
    Editor& editor;
    ScriptHost& host;
    std::string& log;
    const ScriptCommand& command;

    const std::string& arg(size_t i) const { return line.words[i + 1]; }
    Error fail(const std::string& message) const { return line_error(file, line, message); }
    Status wrap(Status status) const { return status ? status : Status(fail(describe(status.error()))); }
    // Parses argument `i` as a frame; on failure says what was expected.
    Status frame_arg(size_t i, const char* what, int& out) const {
        if (!parse_frame(arg(i), out))
            return fail("expected " + std::string(what) + " as a frame number, got " + quote_token(arg(i)));
        return Ok{};
    }
};

namespace {

Status run_add_mark(const ScriptContext& c) {
    int frame = 0;
    if (Status ok = c.frame_arg(0, "FRAME", frame); !ok) return ok;
    return c.wrap(c.editor.add_mark(frame));
}

Status run_remove_mark(const ScriptContext& c) {
    int frame = 0;
    if (Status ok = c.frame_arg(0, "FRAME", frame); !ok) return ok;
    return c.wrap(c.editor.remove_mark(frame));
}

Status run_move_mark(const ScriptContext& c) {
    int from = 0, to = 0;
    if (Status ok = c.frame_arg(0, "FROM", from); !ok) return ok;
    if (Status ok = c.frame_arg(1, "TO", to); !ok) return ok;
    return c.wrap(c.editor.move_mark(from, to));
}

Status run_trim(const ScriptContext& c) {
    int first = 0, last = 0;
    if (Status ok = c.frame_arg(0, "FIRST", first); !ok) return ok;
    if (Status ok = c.frame_arg(1, "LAST", last); !ok) return ok;
    return c.wrap(c.editor.set_trim(first, last));
}

Status run_in_place(const ScriptContext& c) {
    if (c.arg(0) != "on" && c.arg(0) != "off") return c.fail("expected on or off, got " + quote_token(c.arg(0)));
    return c.wrap(c.editor.set_in_place(c.arg(0) == "on"));
}

Status run_set_view(const ScriptContext& c) {
    if (c.arg(1) != "on" && c.arg(1) != "off") return c.fail("expected on or off, got " + quote_token(c.arg(1)));
    return c.wrap(c.host.set_view(c.arg(0), c.arg(1) == "on"));
}

Status run_export(const ScriptContext& c) {
    Result<Motion> motion = c.editor.edited_motion();
    if (!motion) return c.fail(describe(motion.error()));
    if (Status saved = save_motion(*motion, c.arg(0)); !saved) return c.fail(describe(saved.error()));
    c.log += "exported " + c.arg(0) + " (" + std::to_string(motion->frame_count()) + " frames)\n";
    return Ok{};
}

Status run_synthesize(const ScriptContext& c) {
    Result<int> frames = c.host.synthesize();
    if (!frames) return c.fail(describe(frames.error()));
    c.log +=
        "synthesized " + std::to_string(*frames) + " frames (" + method_name(c.editor.state().synthesis.method) + ")\n";
    return Ok{};
}

Status run_start_synthesis(const ScriptContext& c) {
    if (Status started = c.host.start_synthesis(); !started) return c.fail(describe(started.error()));
    c.log += "started a synthesis (" + std::string(method_name(c.editor.state().synthesis.method)) + ")\n";
    return Ok{};
}

Status run_wait_progress(const ScriptContext& c) {
    double progress = 0.0;
    if (!parse_double(c.arg(0), progress) || !(progress >= 0.0 && progress <= 1.0))
        return c.fail("expected a progress between 0 and 1, got " + quote_token(c.arg(0)));
    return c.wrap(c.host.wait_for_synthesis(progress));
}

Status run_cancel_synthesis(const ScriptContext& c) { return c.wrap(c.host.cancel_synthesis()); }

Status run_export_synthesis(const ScriptContext& c) {
    if (Status saved = c.host.export_synthesis(c.arg(0)); !saved) return c.fail(describe(saved.error()));
    c.log += "exported " + c.arg(0) + "\n";
    return Ok{};
}

Status run_export_as(const ScriptContext& c) {
    ExportRequest request;
    if (!parse_export_source(c.arg(0), request.source))
        return c.fail("expected original or synthesized, got " + quote_token(c.arg(0)));
    request.path = c.arg(1);
    Result<std::string> written = c.host.export_as(request);
    if (!written) return c.fail(describe(written.error()));
    c.log += *written + "\n";
    return Ok{};
}

// The UI's opens do not stop the script on failure: the dialog shows it and assert-error checks it.
void log_ui_open(const ScriptContext& c, const std::string& path, const Status& opened) {
    c.log += (opened ? "opened " : "could not open ") + path + (opened ? "" : ": " + describe(opened.error())) + "\n";
}

Status run_open(const ScriptContext& c, Status opened) {
    if (!opened) return c.wrap(opened);
    c.host.opened(c.arg(0));
    return Ok{};
}

Status run_open_clip(const ScriptContext& c) { return run_open(c, c.editor.open_clip(c.arg(0))); }

Status run_open_project(const ScriptContext& c) { return run_open(c, c.editor.open_project(c.arg(0))); }

Status run_save_project(const ScriptContext& c) {
    if (Status saved = c.wrap(c.editor.save_project(c.arg(0))); !saved) return saved;
    c.log += "saved " + c.arg(0) + "\n";
    return Ok{};
}

Status run_browse_open(const ScriptContext& c) {
    log_ui_open(c, c.arg(0), c.host.open_as_user(c.arg(0)));
    return Ok{};
}

Status run_open_recent(const ScriptContext& c) {
    int n = 0;
    if (Status ok = c.frame_arg(0, "N", n); !ok) return ok;
    const std::vector<std::string> recent = c.host.recent_files();
    if (n < 1 || n > int(recent.size()))
        return c.fail("expected N between 1 and " + std::to_string(recent.size()) + " (the recent files), got " +
                      std::to_string(n));
    log_ui_open(c, recent[size_t(n - 1)], c.host.open_recent(recent[size_t(n - 1)]));
    return Ok{};
}

Status run_drop(const ScriptContext& c) {
    const std::vector<std::string> paths(c.line.words.begin() + 1, c.line.words.end());
    Result<std::string> dropped = c.host.drop_files(paths);
    if (!dropped) return c.fail(describe(dropped.error()));
    c.log += "dropped: " + *dropped + "\n";
    return Ok{};
}

Status run_assert_error(const ScriptContext& c) {
    const std::string shown = c.host.error_shown();
    if (c.arg(0) == "none") {
        if (!shown.empty()) return c.fail("expected no error dialog, found one saying: " + shown);
        return Ok{};
    }
    if (shown.empty()) return c.fail("expected an error dialog saying " + quote_token(c.arg(0)) + ", found none");
    if (shown.find(c.arg(0)) == std::string::npos)
        return c.fail("expected the error dialog to say " + quote_token(c.arg(0)) + ", it says: " + shown);
    c.host.dismiss_error();
    return Ok{};
}

Status run_assert_clip(const ScriptContext& c) {
    const ClipState* clip = c.editor.state().current_clip();
    const std::string actual = clip ? std::filesystem::path(clip->path).filename().string() : "none";
    if (actual != c.arg(0)) return c.fail("expected the clip " + c.arg(0) + ", got " + actual);
    return Ok{};
}

Status run_assert_frames(const ScriptContext& c) {
    int expected = 0;
    if (Status ok = c.frame_arg(0, "N", expected); !ok) return ok;
    if (c.editor.current_frame_count() != expected)
        return c.fail("expected " + std::to_string(expected) + " frames, got " +
                      std::to_string(c.editor.current_frame_count()));
    return Ok{};
}

Status check_frame_in_clip(const ScriptContext& c, int frame) {
    const int frames = c.editor.current_frame_count();
    if (frames == 0) return c.fail("expected an open clip (open PATH)");
    if (frame < 0 || frame >= frames)
        return c.fail("expected a frame between 0 and " + std::to_string(frames - 1) + ", got " +
                      std::to_string(frame));
    return Ok{};
}

Status run_frame(const ScriptContext& c) {
    int frame = 0;
    if (Status ok = c.frame_arg(0, "N", frame); !ok) return ok;
    if (Status ok = check_frame_in_clip(c, frame); !ok) return ok;
    return c.wrap(c.host.show_frame(frame));
}

Status run_screenshot(const ScriptContext& c) {
    std::optional<int> frame;
    if (c.line.words.size() == 4) {
        if (c.arg(1) != "--frame") return c.fail("expected --frame N after the PATH, got " + quote_token(c.arg(1)));
        int n = 0;
        if (Status ok = c.frame_arg(2, "N", n); !ok) return ok;
        if (Status ok = check_frame_in_clip(c, n); !ok) return ok;
        frame = n;
    } else if (c.line.words.size() != 2) {
        return c.fail("expected " + c.command.usage());
    }
    if (Status shot = c.host.screenshot(c.arg(0), frame); !shot) return c.fail(describe(shot.error()));
    c.log += "wrote " + c.arg(0) + "\n";
    return Ok{};
}

Status run_assert_marks(const ScriptContext& c) {
    std::vector<int> expected;
    if (!parse_frame_list(c.arg(0), expected))
        return c.fail("expected marks as F1,F2,... or none, got " + quote_token(c.arg(0)));
    const ClipState* clip = c.editor.state().current_clip();
    const std::vector<int> actual = clip ? clip->marks : std::vector<int>{};
    if (actual != expected) return c.fail("expected marks " + marks_text(expected) + ", got " + marks_text(actual));
    return Ok{};
}

Status run_detect_marks(const ScriptContext& c) { return c.wrap(c.editor.detect_marks()); }

Status run_set(const ScriptContext& c) { return c.wrap(c.editor.set_parameter(c.arg(0), c.arg(1))); }

Status run_undo(const ScriptContext& c) {
    return c.editor.undo() ? Status(Ok{}) : Status(c.fail("expected something to undo"));
}

Status run_redo(const ScriptContext& c) {
    return c.editor.redo() ? Status(Ok{}) : Status(c.fail("expected something to redo"));
}

Status run_assert_clean(const ScriptContext& c) {
    return c.editor.is_clean() ? Status(Ok{}) : Status(c.fail("expected no unsaved edits, found some"));
}

Status run_assert_dirty(const ScriptContext& c) {
    return !c.editor.is_clean() ? Status(Ok{}) : Status(c.fail("expected unsaved edits, found none"));
}

Status run_crash(const ScriptContext& c) {
    c.host.crash();
    return Ok{};
}

// `drop` takes at most this many paths (a window takes any number; this bounds a bad line).
constexpr size_t kMaxDropPaths = 64;

// "method, frames, ... or cleanup": the names `set` takes, from core's parameter table.
std::string parameter_names() {
    std::vector<std::string_view> names;
    for (const Parameter& parameter : synthesis_parameters()) names.push_back(parameter.name);
    return or_list(names);
}

std::vector<ScriptCommand> make_script_commands() {
    const std::string ui_open_failure = "; a failure shows the error dialog, the document stays and the script goes on";
    return {
        // files
        {"open", "PATH", "opens a motion (BVH, ASF/AMC, glTF) as the current clip", 1, 1, run_open_clip},
        {"open-project", "PATH", "opens a project (.json) and every clip in it", 1, 1, run_open_project},
        {"save-project", "PATH", "saves the project; it becomes the clean state", 1, 1, run_save_project},
        {"export", "PATH", "writes the current clip as edited (.bvh, .gltf, .glb)", 1, 1, run_export},
        {"export-as", "original|synthesized PATH", "File > Export...: the clip as edited or the synthesized walk", 2, 2,
         run_export_as},
        {"browse-open", "PATH", "File > Open... with PATH chosen" + ui_open_failure, 1, 1, run_browse_open},
        {"open-recent", "N", "File > Recent files, 1 = the most recent" + ui_open_failure, 1, 1, run_open_recent},
        {"drop", "PATH...", "drags and drops the files on the window" + ui_open_failure, 1, kMaxDropPaths, run_drop},
        // edits (undoable)
        {"add-mark", "FRAME", "adds a stride mark (frames of the untrimmed clip)", 1, 1, run_add_mark},
        {"remove-mark", "FRAME", "removes a stride mark", 1, 1, run_remove_mark},
        {"move-mark", "FROM TO", "moves the stride mark at FROM to TO", 2, 2, run_move_mark},
        {"detect-marks", "", "replaces the marks by the detected right-foot touchdowns", 0, 0, run_detect_marks},
        {"trim", "FIRST LAST", "keeps frames FIRST to LAST (inclusive)", 2, 2, run_trim},
        {"in-place", "on|off", "removes the root's horizontal travel (on) or keeps it (off)", 1, 1, run_in_place},
        {"set", "PARAM VALUE",
         "sets a synthesis parameter: " + parameter_names() + " (values as motex-cli synth --help states them)", 2, 2,
         run_set},
        {"undo", "", "undoes the last edit", 0, 0, run_undo},
        {"redo", "", "redoes the last undone edit", 0, 0, run_redo},
        // the window
        {"frame", "N", "shows frame N", 1, 1, run_frame},
        {"screenshot", "PATH [--frame N]", "writes the window to a PNG, showing frame N when given", 1, 3,
         run_screenshot},
        {"set-view", overlay_switch_usage() + " on|off", "shows or hides a viewport overlay (a view setting, no undo)",
         2, 2, run_set_view},
        {"synthesize", "", "synthesizes from the current clip and settings and waits for the result", 0, 0,
         run_synthesize},
        {"export-synthesis", "PATH", "writes the last synthesized walk (.bvh, .gltf, .glb)", 1, 1,
         run_export_synthesis},
        {"start-synthesis", "", "starts synthesizing in the background, as the live preview does", 0, 0,
         run_start_synthesis},
        {"wait-progress", "P", "waits until the running synthesis has come to P (0 to 1)", 1, 1, run_wait_progress},
        {"cancel-synthesis", "", "the Synthesis window's Cancel button", 0, 0, run_cancel_synthesis},
        // checks
        {"assert-error", "TEXT|none", "checks the error dialog says TEXT, then closes it with OK; or that none is up",
         1, 1, run_assert_error},
        {"assert-clip", "NAME|none", "checks the current clip's file name, or that there is no clip", 1, 1,
         run_assert_clip},
        {"assert-frames", "N", "checks the current clip's frame count", 1, 1, run_assert_frames},
        {"assert-marks", "F1,F2,...", "checks the current clip's marks (none: no marks)", 1, 1, run_assert_marks},
        {"assert-clean", "", "checks there are no unsaved edits", 0, 0, run_assert_clean},
        {"assert-dirty", "", "checks there are unsaved edits", 0, 0, run_assert_dirty},
        {"crash", "", "testing: kills the process on the spot, without clean-up (the autosave stays)", 0, 0, run_crash},
    };
}

// Breaks `text` into lines of at most `width` characters at spaces (a longer word keeps its line).
std::vector<std::string> wrap_words(const std::string& text, size_t width) {
    std::vector<std::string> lines(1);
    size_t start = 0;
    while (start < text.size()) {
        const size_t end = std::min(text.find(' ', start), text.size());
        const std::string word = text.substr(start, end - start);
        if (!lines.back().empty() && lines.back().size() + 1 + word.size() > width) lines.emplace_back();
        lines.back() += (lines.back().empty() ? "" : " ") + word;
        start = end + 1;
    }
    return lines;
}

}  // namespace

Result<std::vector<ScriptLine>> parse_script(std::string_view text, const std::string& file) {
    std::vector<ScriptLine> lines;
    int number = 0;
    size_t start = 0;
    while (start < text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        std::string_view row = text.substr(start, end - start);
        start = end + 1;
        ++number;
        if (!row.empty() && row.back() == '\r') row.remove_suffix(1);
        ScriptLine line{number, {}};
        size_t i = 0;
        while (i < row.size()) {
            const char ch = row[i];
            if (ch == ' ' || ch == '\t') {
                ++i;
            } else if (ch == '\0') {
                return make_error(file, "expected text, found a NUL byte", number, int(i) + 1);
            } else if (ch == '#' && line.words.empty()) {
                break;
            } else if (ch == '"') {
                const size_t close = row.find('"', i + 1);
                if (close == std::string_view::npos)
                    return make_error(file, "expected a closing \"", number, int(i) + 1);
                line.words.emplace_back(row.substr(i + 1, close - i - 1));
                i = close + 1;
            } else {
                size_t j = i;
                while (j < row.size() && row[j] != ' ' && row[j] != '\t') ++j;
                line.words.emplace_back(row.substr(i, j - i));
                i = j;
            }
        }
        if (!line.words.empty()) lines.push_back(std::move(line));
    }
    return lines;
}

const std::vector<ScriptCommand>& script_commands() {
    static const std::vector<ScriptCommand> commands = make_script_commands();
    return commands;
}

const ScriptCommand* find_script_command(std::string_view name) {
    for (const ScriptCommand& command : script_commands())
        if (command.name == name) return &command;
    return nullptr;
}

std::string script_command_names() {
    std::vector<std::string> names;
    for (const ScriptCommand& command : script_commands()) names.push_back(command.name);
    std::sort(names.begin(), names.end());
    std::string out;
    for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
    return out;
}

std::string script_help_text() {
    // A usage wider than the column puts its help on the next line; help wraps at 100 columns.
    constexpr size_t kUsageColumn = 28, kHelpWidth = 100 - kUsageColumn - 4;
    const std::string indent(kUsageColumn + 4, ' ');
    std::string out;
    for (const ScriptCommand& command : script_commands()) {
        const std::string usage = command.usage();
        out += "  " + usage;
        if (usage.size() > kUsageColumn)
            out += "\n" + indent;
        else
            out += std::string(kUsageColumn + 2 - usage.size(), ' ');
        const std::vector<std::string> help = wrap_words(command.help, kHelpWidth);
        for (size_t i = 0; i < help.size(); ++i) out += (i == 0 ? "" : indent) + help[i] + "\n";
    }
    return out;
}

Status run_script(const std::vector<ScriptLine>& lines, const std::string& file, Editor& editor, ScriptHost& host,
                  std::string& log) {
    for (const ScriptLine& line : lines) {
        const ScriptCommand* command = find_script_command(line.words.front());
        if (command == nullptr)
            return make_error(
                file, "expected a command (" + script_command_names() + "), got " + quote_token(line.words.front()),
                line.line);
        const size_t args = line.words.size() - 1;
        if (args < command->min_args || args > command->max_args)
            return line_error(file, line, "expected " + command->usage());
        const ScriptContext context{file, line, editor, host, log, *command};
        if (Status ok = command->run(context); !ok) return ok;
        host.after_line(line);
    }
    return Ok{};
}

std::string marks_text(const std::vector<int>& marks) {
    if (marks.empty()) return "none";
    std::string out;
    for (const int m : marks) out += (out.empty() ? "" : ",") + std::to_string(m);
    return out;
}

}  // namespace motex::app
