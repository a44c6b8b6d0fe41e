#pragma once
// `motex --script FILE`: lines of UI commands run through the same Editor the panels use.
// The commands are one table, script_commands(): the dispatcher, the usage errors, the
// unknown-command error's list and `motex --help` all come from it, so a new command is one
// entry there (script.cpp).
// One command per line; blank lines and lines starting with # are skipped; a word with spaces
// goes in double quotes. Relative paths are relative to the working folder.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/model/editor.h"
#include "app/model/export_request.h"
#include "core/error.h"

namespace motex::app {

struct ScriptLine {
    int line = 0;                    // 1-based line in the script file
    std::vector<std::string> words;  // the command, then its arguments
};

// Splits the script into commands. Fails only on an unterminated quote or a NUL byte.
Result<std::vector<ScriptLine>> parse_script(std::string_view text, const std::string& file);

// What a script needs beyond the Editor: the window (frames, pictures) and the process.
class ScriptHost {
public:
    virtual ~ScriptHost() = default;
    // Shows frame `frame` of the current clip (already checked to be inside it).
    virtual Status show_frame(int frame) = 0;
    // Renders the window to a PNG at `path`, at `frame` when given.
    virtual Status screenshot(const std::string& path, std::optional<int> frame) = 0;
    // Synthesizes from the current clip and settings and waits; the result is then shown.
    // Returns the synthesized frame count.
    virtual Result<int> synthesize() = 0;
    // Writes the last synthesized walk (.bvh, .gltf, .glb).
    virtual Status export_synthesis(const std::string& path) = 0;
    // Starts a synthesis in the background, as the live preview does (its progress shows in
    // the Synthesis window); waits until the running one has come to `progress` (0 .. 1), or
    // fails when none runs; cancels it as the window's Cancel button does.
    virtual Status start_synthesis() { return no_app("start-synthesis"); }
    virtual Status wait_for_synthesis(double progress) {
        (void)progress;
        return no_app("wait-progress");
    }
    virtual Status cancel_synthesis() { return no_app("cancel-synthesis"); }
    // After every line (the app refreshes its view and ticks the autosave here).
    virtual void after_line(const ScriptLine& line) = 0;
    // Ends the process without any clean-up, as a crash would.
    virtual void crash() = 0;

    // The UI's file actions (app/app.h). Without an app they refuse, saying so.
    // After the script's own open / open-project succeeded (the app lists it in recent files).
    virtual void opened(const std::string& path) { (void)path; }
    // File > Open... with `path` chosen; a failure is shown in the error dialog.
    virtual Status open_as_user(const std::string& path) { return no_app(path); }
    // File > Recent files: the list (most recent first) and opening one of it.
    virtual std::vector<std::string> recent_files() const { return {}; }
    virtual Status open_recent(const std::string& path) { return no_app(path); }
    // Drag and drop of `paths`; returns what happened, as the user is told.
    virtual Result<std::string> drop_files(const std::vector<std::string>& paths) { return no_app(paths.front()); }
    // File > Export...'s Export button.
    virtual Result<std::string> export_as(const ExportRequest& request) { return no_app(request.path); }
    // Turns a viewport overlay ("trails", "contacts", "stride-marks") on or off.
    virtual Status set_view(const std::string& name, bool shown) {
        (void)shown;
        return no_app(name);
    }
    // The error dialog's message ("" when none is up), and its OK button.
    virtual std::string error_shown() const { return ""; }
    virtual void dismiss_error() {}

private:
    static Error no_app(const std::string& path) {
        return make_error(path, "expected the app to do this (no window here)");
    }
};

// A line being run: the editor, the host and the log it writes to (defined in script.cpp).
struct ScriptContext;

struct ScriptCommand {
    std::string name;       // "move-mark"
    std::string arguments;  // "FROM TO" ("" when none): the usage error says "expected move-mark FROM TO"
    std::string help;       // one line, what it does
    size_t min_args = 0, max_args = 0;
    Status (*run)(const ScriptContext&) = nullptr;  // called with the argument count already checked

    std::string usage() const { return arguments.empty() ? name : name + " " + arguments; }
};

// Every command, in the order the help lists them (by subject: files, edits, view, checks).
const std::vector<ScriptCommand>& script_commands();
// The command called `name`; null when there is none.
const ScriptCommand* find_script_command(std::string_view name);
// Every command's name in alphabetical order, comma-separated: the unknown-command error's list.
std::string script_command_names();
// One line per command, "  move-mark FROM TO    moves the mark at FROM to TO", for `motex --help`.
std::string script_help_text();

// Runs every line in order and stops at the first failure, an Error naming the script file
// and line ("walk.script:4: error: add-mark: expected a frame between 0 and 342, got 400").
// `log` receives one line per file written.
Status run_script(const std::vector<ScriptLine>& lines, const std::string& file, Editor& editor, ScriptHost& host,
                  std::string& log);

// "12,130,250" for marks, "none" when empty (the format assert-marks takes).
std::string marks_text(const std::vector<int>& marks);

}  // namespace motex::app
