// `motex --script FILE`: the UI commands of app/model/script.h run through the app's own
// Editor in a hidden window, so screenshots show exactly what the panels would.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

#include "app/headless_stage.h"
#include "app/model/app_settings.h"
#include "app/model/autosave.h"
#include "app/model/script.h"
#include "app/runners.h"
#include "core/io/motion_file.h"
#include "core/io/text_scanner.h"

namespace motex::app {

namespace {

constexpr size_t kMaxScriptBytes = size_t(16) << 20;

int fail(const Error& error) {
    std::fprintf(stderr, "motex: %s\n",
                 error.file.empty() ? ("error: " + error.message).c_str() : error.to_string().c_str());
    return 1;
}

double now_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

class WindowScriptHost final : public ScriptHost {
public:
    WindowScriptHost(HeadlessStage& stage, Autosave& autosave) : m_stage(stage), m_autosave(autosave) {}

    Status show_frame(int frame) override {
        m_stage.app->sync_document(false);
        m_stage.app->playback().seek(frame);
        return Ok{};
    }
    Status screenshot(const std::string& path, std::optional<int> frame) override {
        m_stage.app->sync_document(false);
        if (frame) m_stage.app->playback().seek(*frame);
        return write_screenshot(m_stage, path);
    }
    Result<int> synthesize() override {
        m_stage.app->sync_document(false);
        if (Status done = m_stage.app->synthesize_now(); !done) return done.error();
        return m_stage.app->preview()->frame_count();
    }
    Status start_synthesis() override {
        m_stage.app->sync_document(false);
        return m_stage.app->start_synthesis();
    }
    Status wait_for_synthesis(double progress) override {
        constexpr auto kPoll = std::chrono::milliseconds(2);
        while (m_stage.app->synthesis_progress() < progress) {
            if (!m_stage.app->synthesis_running())
                return engine_error("expected a synthesis running to progress " + std::to_string(progress) +
                                    ", but none is");
            std::this_thread::sleep_for(kPoll);
        }
        return Ok{};
    }
    // As the button, and then until the run has stopped, so the next line sees it stopped.
    Status cancel_synthesis() override {
        constexpr auto kLongest = std::chrono::seconds(5);
        m_stage.app->cancel_synthesis();
        const auto end = std::chrono::steady_clock::now() + kLongest;
        while (m_stage.app->synthesis_running()) {
            if (std::chrono::steady_clock::now() > end) return engine_error("expected the cancelled synthesis to stop");
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        return Ok{};
    }
    Status export_synthesis(const std::string& path) override {
        const Document* preview = m_stage.app->preview();
        if (preview == nullptr) return make_error(path, "expected a synthesized walk to export: run synthesize first");
        return save_motion(preview->motion, path);
    }
    void after_line(const ScriptLine& line) override {
        (void)line;
        m_stage.app->sync_document(false);
        tick_autosave();
    }
    void opened(const std::string& path) override { m_stage.app->remember_opened(path); }
    Status open_as_user(const std::string& path) override { return m_stage.app->open_from_ui(path, false); }
    std::vector<std::string> recent_files() const override { return m_stage.app->settings().recent_files; }
    Status open_recent(const std::string& path) override { return m_stage.app->open_recent(path); }
    Result<std::string> drop_files(const std::vector<std::string>& paths) override {
        return describe_drop(m_stage.app->open_dropped(paths));
    }
    Result<std::string> export_as(const ExportRequest& request) override { return m_stage.app->export_motion(request); }
    Status set_view(const std::string& name, bool shown) override { return m_stage.app->set_view(name, shown); }
    std::string error_shown() const override { return m_stage.app->error_message(); }
    void dismiss_error() override { m_stage.app->dismiss_error(); }
    void crash() override {
        tick_autosave();
        std::fflush(nullptr);
        // A real kill: no destructors, no clean-exit removal of the autosave.
        std::raise(SIGKILL);
    }
    void tick_autosave() {
        const Editor& editor = m_stage.app->editor();
        if (Status saved = m_autosave.update(editor.state(), editor.revision(), editor.is_clean(),
                                             editor.project_path(), now_seconds());
            !saved)
            std::fprintf(stderr, "motex: warning: autosave failed: %s\n", saved.error().to_string().c_str());
    }

private:
    HeadlessStage& m_stage;
    Autosave& m_autosave;
};

// Takes over the autosave of a session that did not exit cleanly; a note when there is none.
Status recover_autosave(Editor& editor, const std::string& path, bool& recovered_any) {
    Result<std::optional<ProjectFile>> found = find_recovery(path);
    if (!found) return found.error();
    if (!found->has_value()) {
        std::fprintf(stderr, "motex: note: no autosave to recover at %s\n", path.c_str());
        return Ok{};
    }
    if (Status recovered = editor.recover(**found); !recovered) return recovered;
    recovered_any = true;
    std::printf("recovered %zu clip(s) from %s\n", (*found)->state.clips.size(), path.c_str());
    return Ok{};
}

}  // namespace

int run_script_mode(const AppOptions& options) {
    const std::string& script_path = *options.script;
    std::string text;
    if (Status read = read_text_file(script_path, text, kMaxScriptBytes); !read) return fail(read.error());
    Result<std::vector<ScriptLine>> lines = parse_script(text, script_path);
    if (!lines) return fail(lines.error());

    Editor editor;
    const std::string autosave_path = default_autosave_path();
    bool recovered_any = false;
    if (options.recover)
        if (Status recovered = recover_autosave(editor, autosave_path, recovered_any); !recovered)
            return fail(recovered.error());
    if (!options.file.empty())
        if (Status opened =
                is_project_path(options.file) ? editor.open_project(options.file) : editor.open_clip(options.file);
            !opened)
            return fail(opened.error());

    Result<HeadlessStage> stage =
        create_headless_stage(options.width, options.height, options.msaa_samples, std::move(editor));
    if (stage) {
        stage->app->show_only(options.panel);  // --panel: the script's screenshots show that panel
        stage->app->show_plots(options.plots);
        stage->app->set_skeleton_copies(options.skeletons);
    }
    if (!stage) return fail(stage.error());
    // The recent files and last folder are the user's, as in the window: a script that opens
    // files adds them (tests point XDG_CONFIG_HOME at a scratch folder). A bad file is ignored.
    const std::string settings_path = default_settings_path();
    Result<AppSettings> settings = load_settings(settings_path);
    if (!settings) std::fprintf(stderr, "motex: warning: settings ignored: %s\n", settings.error().to_string().c_str());
    stage->app->use_settings(settings ? *settings : AppSettings{}, settings_path);
    Autosave autosave(autosave_path, options.autosave_interval);
    if (recovered_any) {
        autosave.claim();
    } else if (Result<std::optional<ProjectFile>> waiting = find_recovery(autosave_path); !waiting || *waiting) {
        // A crashed session's work (or a file we cannot read): never write over it.
        autosave.leave_alone();
        std::fprintf(stderr,
                     "motex: note: keeping the autosave of an earlier session at %s (--recover takes it over); "
                     "this script's edits are not autosaved\n",
                     autosave_path.c_str());
    }
    WindowScriptHost host(*stage, autosave);

    std::string log;
    const Status ran = run_script(*lines, script_path, stage->app->editor(), host, log);
    std::fputs(log.c_str(), stdout);
    // Reaching here is a clean exit (a crash never does): nothing of ours is left to recover.
    autosave.remove_own();
    if (!ran) return fail(ran.error());
    std::printf("ran %zu line(s) of %s\n", lines->size(), script_path.c_str());
    return 0;
}

}  // namespace motex::app
