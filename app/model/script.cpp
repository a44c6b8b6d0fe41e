#include "app/model/script.h"

#include <filesystem>
#include <functional>
#include <map>

#include "core/io/motion_file.h"
#include "core/io/text_scanner.h"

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

struct Context {
    const std::string& file;
    const ScriptLine& line;
    Editor& editor;
    ScriptHost& host;
    std::string& log;

    const std::string& arg(size_t i) const { return line.words[i + 1]; }
    Error fail(const std::string& message) const { return line_error(file, line, message); }
    Status wrap(Status status) const { return status ? status : Status(fail(describe(status.error()))); }
    // Parses argument `i` as a frame; on failure says what was expected.
    Status frame_arg(size_t i, const char* what, int& out) const {
        if (!parse_frame(arg(i), out)) return fail("expected " + std::string(what) + " as a frame number, got " + quote_token(arg(i)));
        return Ok{};
    }
};

struct CommandSpec {
    size_t min_args, max_args;
    const char* usage;
    std::function<Status(const Context&)> run;
};

Status run_add_mark(const Context& c) {
    int frame = 0;
    if (Status ok = c.frame_arg(0, "FRAME", frame); !ok) return ok;
    return c.wrap(c.editor.add_mark(frame));
}

Status run_remove_mark(const Context& c) {
    int frame = 0;
    if (Status ok = c.frame_arg(0, "FRAME", frame); !ok) return ok;
    return c.wrap(c.editor.remove_mark(frame));
}

Status run_move_mark(const Context& c) {
    int from = 0, to = 0;
    if (Status ok = c.frame_arg(0, "FROM", from); !ok) return ok;
    if (Status ok = c.frame_arg(1, "TO", to); !ok) return ok;
    return c.wrap(c.editor.move_mark(from, to));
}

Status run_trim(const Context& c) {
    int first = 0, last = 0;
    if (Status ok = c.frame_arg(0, "FIRST", first); !ok) return ok;
    if (Status ok = c.frame_arg(1, "LAST", last); !ok) return ok;
    return c.wrap(c.editor.set_trim(first, last));
}

Status run_in_place(const Context& c) {
    if (c.arg(0) != "on" && c.arg(0) != "off") return c.fail("expected on or off, got " + quote_token(c.arg(0)));
    return c.wrap(c.editor.set_in_place(c.arg(0) == "on"));
}

Status run_set_view(const Context& c) {
    if (c.arg(1) != "on" && c.arg(1) != "off") return c.fail("expected on or off, got " + quote_token(c.arg(1)));
    return c.wrap(c.host.set_view(c.arg(0), c.arg(1) == "on"));
}

Status run_export(const Context& c) {
    Result<Motion> motion = c.editor.edited_motion();
    if (!motion) return c.fail(describe(motion.error()));
    if (Status saved = save_motion(*motion, c.arg(0)); !saved) return c.fail(describe(saved.error()));
    c.log += "exported " + c.arg(0) + " (" + std::to_string(motion->frame_count()) + " frames)\n";
    return Ok{};
}

Status run_synthesize(const Context& c) {
    Result<int> frames = c.host.synthesize();
    if (!frames) return c.fail(describe(frames.error()));
    c.log += "synthesized " + std::to_string(*frames) + " frames (" +
             method_name(c.editor.state().synthesis.method) + ")\n";
    return Ok{};
}

Status run_export_synthesis(const Context& c) {
    if (Status saved = c.host.export_synthesis(c.arg(0)); !saved) return c.fail(describe(saved.error()));
    c.log += "exported " + c.arg(0) + "\n";
    return Ok{};
}

Status run_export_as(const Context& c) {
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
void log_ui_open(const Context& c, const std::string& path, const Status& opened) {
    c.log += (opened ? "opened " : "could not open ") + path + (opened ? "" : ": " + describe(opened.error())) + "\n";
}

Status run_open(const Context& c, bool project) {
    Status opened = project ? c.editor.open_project(c.arg(0)) : c.editor.open_clip(c.arg(0));
    if (!opened) return c.wrap(opened);
    c.host.opened(c.arg(0));
    return Ok{};
}

Status run_open_recent(const Context& c) {
    int n = 0;
    if (Status ok = c.frame_arg(0, "N", n); !ok) return ok;
    const std::vector<std::string> recent = c.host.recent_files();
    if (n < 1 || n > int(recent.size()))
        return c.fail("expected N between 1 and " + std::to_string(recent.size()) + " (the recent files), got " + std::to_string(n));
    log_ui_open(c, recent[size_t(n - 1)], c.host.open_recent(recent[size_t(n - 1)]));
    return Ok{};
}

Status run_drop(const Context& c) {
    const std::vector<std::string> paths(c.line.words.begin() + 1, c.line.words.end());
    Result<std::string> dropped = c.host.drop_files(paths);
    if (!dropped) return c.fail(describe(dropped.error()));
    c.log += "dropped: " + *dropped + "\n";
    return Ok{};
}

Status run_assert_error(const Context& c) {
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

Status run_assert_clip(const Context& c) {
    const ClipState* clip = c.editor.state().current_clip();
    const std::string actual = clip ? std::filesystem::path(clip->path).filename().string() : "none";
    if (actual != c.arg(0)) return c.fail("expected the clip " + c.arg(0) + ", got " + actual);
    return Ok{};
}

Status run_assert_frames(const Context& c) {
    int expected = 0;
    if (Status ok = c.frame_arg(0, "N", expected); !ok) return ok;
    if (c.editor.current_frame_count() != expected)
        return c.fail("expected " + std::to_string(expected) + " frames, got " + std::to_string(c.editor.current_frame_count()));
    return Ok{};
}

Status check_frame_in_clip(const Context& c, int frame) {
    const int frames = c.editor.current_frame_count();
    if (frames == 0) return c.fail("expected an open clip (open PATH)");
    if (frame < 0 || frame >= frames)
        return c.fail("expected a frame between 0 and " + std::to_string(frames - 1) + ", got " + std::to_string(frame));
    return Ok{};
}

Status run_frame(const Context& c) {
    int frame = 0;
    if (Status ok = c.frame_arg(0, "N", frame); !ok) return ok;
    if (Status ok = check_frame_in_clip(c, frame); !ok) return ok;
    return c.wrap(c.host.show_frame(frame));
}

Status run_screenshot(const Context& c) {
    std::optional<int> frame;
    if (c.line.words.size() == 4) {
        if (c.arg(1) != "--frame") return c.fail("expected --frame N after the PATH, got " + quote_token(c.arg(1)));
        int n = 0;
        if (Status ok = c.frame_arg(2, "N", n); !ok) return ok;
        if (Status ok = check_frame_in_clip(c, n); !ok) return ok;
        frame = n;
    } else if (c.line.words.size() != 2) {
        return c.fail("expected screenshot PATH [--frame N]");
    }
    if (Status shot = c.host.screenshot(c.arg(0), frame); !shot) return c.fail(describe(shot.error()));
    c.log += "wrote " + c.arg(0) + "\n";
    return Ok{};
}

Status run_assert_marks(const Context& c) {
    std::vector<int> expected;
    if (!parse_frame_list(c.arg(0), expected))
        return c.fail("expected marks as F1,F2,... or none, got " + quote_token(c.arg(0)));
    const ClipState* clip = c.editor.state().current_clip();
    const std::vector<int> actual = clip ? clip->marks : std::vector<int>{};
    if (actual != expected) return c.fail("expected marks " + marks_text(expected) + ", got " + marks_text(actual));
    return Ok{};
}

const std::map<std::string, CommandSpec>& command_table() {
    static const std::map<std::string, CommandSpec> table = {
        {"open", {1, 1, "open PATH", [](const Context& c) { return run_open(c, false); }}},
        {"open-project", {1, 1, "open-project PATH", [](const Context& c) { return run_open(c, true); }}},
        {"browse-open",
         {1, 1, "browse-open PATH",
          [](const Context& c) {
              log_ui_open(c, c.arg(0), c.host.open_as_user(c.arg(0)));
              return Status(Ok{});
          }}},
        {"open-recent", {1, 1, "open-recent N", run_open_recent}},
        {"drop", {1, 64, "drop PATH...", run_drop}},
        {"export-as", {2, 2, "export-as original|synthesized PATH", run_export_as}},
        {"assert-error", {1, 1, "assert-error TEXT|none", run_assert_error}},
        {"assert-clip", {1, 1, "assert-clip NAME|none", run_assert_clip}},
        {"assert-frames", {1, 1, "assert-frames N", run_assert_frames}},
        {"save-project",
         {1, 1, "save-project PATH",
          [](const Context& c) {
              if (Status saved = c.wrap(c.editor.save_project(c.arg(0))); !saved) return saved;
              c.log += "saved " + c.arg(0) + "\n";
              return Status(Ok{});
          }}},
        {"export", {1, 1, "export PATH", run_export}},
        {"add-mark", {1, 1, "add-mark FRAME", run_add_mark}},
        {"remove-mark", {1, 1, "remove-mark FRAME", run_remove_mark}},
        {"move-mark", {2, 2, "move-mark FROM TO", run_move_mark}},
        {"detect-marks", {0, 0, "detect-marks", [](const Context& c) { return c.wrap(c.editor.detect_marks()); }}},
        {"trim", {2, 2, "trim FIRST LAST", run_trim}},
        {"in-place", {1, 1, "in-place on|off", run_in_place}},
        {"set-view", {2, 2, "set-view trails|contacts|stride-marks on|off", run_set_view}},
        {"set", {2, 2, "set PARAM VALUE", [](const Context& c) { return c.wrap(c.editor.set_parameter(c.arg(0), c.arg(1))); }}},
        {"undo",
         {0, 0, "undo", [](const Context& c) { return c.editor.undo() ? Status(Ok{}) : Status(c.fail("expected something to undo")); }}},
        {"redo",
         {0, 0, "redo", [](const Context& c) { return c.editor.redo() ? Status(Ok{}) : Status(c.fail("expected something to redo")); }}},
        {"frame", {1, 1, "frame N", run_frame}},
        {"synthesize", {0, 0, "synthesize", run_synthesize}},
        {"export-synthesis", {1, 1, "export-synthesis PATH", run_export_synthesis}},
        {"screenshot", {1, 3, "screenshot PATH [--frame N]", run_screenshot}},
        {"assert-marks", {1, 1, "assert-marks F1,F2,...", run_assert_marks}},
        {"assert-clean",
         {0, 0, "assert-clean",
          [](const Context& c) { return c.editor.is_clean() ? Status(Ok{}) : Status(c.fail("expected no unsaved edits, found some")); }}},
        {"assert-dirty",
         {0, 0, "assert-dirty",
          [](const Context& c) { return !c.editor.is_clean() ? Status(Ok{}) : Status(c.fail("expected unsaved edits, found none")); }}},
        {"crash",
         {0, 0, "crash",
          [](const Context& c) {
              c.host.crash();
              return Status(Ok{});
          }}},
    };
    return table;
}

std::string known_commands() {
    std::string out;
    for (const auto& [name, spec] : command_table()) out += (out.empty() ? "" : ", ") + name;
    return out;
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
                if (close == std::string_view::npos) return make_error(file, "expected a closing \"", number, int(i) + 1);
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

Status run_script(const std::vector<ScriptLine>& lines, const std::string& file, Editor& editor, ScriptHost& host,
                  std::string& log) {
    for (const ScriptLine& line : lines) {
        const auto it = command_table().find(line.words.front());
        if (it == command_table().end())
            return make_error(file, "expected a command (" + known_commands() + "), got " + quote_token(line.words.front()),
                              line.line);
        const CommandSpec& spec = it->second;
        const size_t args = line.words.size() - 1;
        if (args < spec.min_args || args > spec.max_args)
            return line_error(file, line, "expected " + std::string(spec.usage));
        const Context context{file, line, editor, host, log};
        if (Status ok = spec.run(context); !ok) return ok;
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
