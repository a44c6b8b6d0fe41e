#pragma once
// The app: the editor (document state + undo), the document shown, the playback state and the
// panels, driven each frame by update (engine) -> display (render) -> gui (ImGui), STYLE.md
// rule 13. It knows nothing of GLFW; the runners (interactive.cpp, headless.cpp,
// script_runner.cpp) own the window and the frame loop.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/document.h"
#include "app/error_popup.h"
#include "app/export_dialog.h"
#include "app/file_browser.h"
#include "app/history_panel.h"
#include "app/layout.h"
#include "app/menu_bar.h"
#include "app/model/app_settings.h"
#include "app/model/editor.h"
#include "app/model/open_files.h"
#include "app/playback.h"
#include "app/plots_window.h"
#include "app/recovery_popup.h"
#include "app/synthesis_panel.h"
#include "app/timeline_panel.h"
#include "app/viewport_panel.h"
#include "core/error.h"
#include "render/scene_renderer.h"

namespace motex::app {

class App {
public:
    explicit App(render::SceneRenderer renderer, Editor editor = {})
        : m_renderer(std::move(renderer)), m_editor(std::move(editor)) {}

    // Opens a motion, or a project when `path` ends in .json, through the editor. On failure
    // the error popup shows why and the current document stays.
    Status open(const std::string& path, bool play);
    // Shows `error` in the popup (e.g. the default file was missing at start-up).
    void report_error(const std::string& title, const Error& error);
    // Asks the user whether to take over `autosave` (the popup's Recover / Discard).
    void offer_recovery(ProjectFile autosave, std::string autosave_path);
    bool recovery_pending() const { return m_recovery.is_pending(); }

    Editor& editor() { return m_editor; }
    const Editor& editor() const { return m_editor; }
    const Document* document() const { return m_document ? m_document.get() : nullptr; }
    Playback& playback() { return m_playback; }
    // "motex - 07_05.bvh *" (the star while there are unsaved edits).
    std::string window_title() const;

    // Rebuilds the shown document when the editor's current clip or in-place flag changed
    // (after an open, an undo of one, a script line). Playback keeps its frame for the same clip.
    void sync_document(bool play);

    // Engine step: input that ImGui did not take, then playback by `seconds` of wall time.
    // Call after ImGui's new frame has begun.
    void update(double seconds);
    // Draws the 3D view into the bound framebuffer.
    void display(const Layout& layout);
    // Builds this frame's ImGui windows.
    void gui(const Layout& layout);

    // Live preview: when allowed (the interactive window; headless runs stay deterministic)
    // every edit re-synthesizes in the background and the result is shown beside the clip.
    void allow_live_preview(bool allowed) { m_live_allowed = allowed; }
    // Synthesizes from the current clip and settings now and waits for the result (scripts).
    Status synthesize_now();
    // Starts a synthesis without waiting (scripts; what the live preview does); how far the
    // running one is (0 .. 1) and whether one runs; the Synthesis window's Cancel button.
    Status start_synthesis() { return request_synthesis(); }
    double synthesis_progress() const { return m_job.progress(); }
    bool synthesis_running() const { return m_job.busy(); }
    void cancel_synthesis();
    // The last synthesized walk, shown beside the clip (null before the first).
    const Document* preview() const { return m_preview ? m_preview.get() : nullptr; }

    // Viewport overlays (View menu): "trails", "contacts" or "stride-marks" on or off. Fails
    // for another name. A view setting: no undo.
    Status set_view(const std::string& name, bool shown);
    // Draws the clip `copies` times in the 3D view (frame-time measurements, --skeletons).
    void set_skeleton_copies(int copies) { m_viewport.set_copies(copies); }
    // The 3D view (its render scale, MSAA samples and render counts; app/viewport_panel.h).
    ViewportPanel& viewport() { return m_viewport; }

    // Draws only `panel` over the whole window (`motex --panel NAME`); nullopt: the whole UI.
    void show_only(std::optional<PanelId> panel) { m_solo = panel; }
    // Shows or hides the docked plots window (View > Plots; shown by default).
    void show_plots(bool shown) { m_show_plots = shown; }
    // Writes the plot of `panel` as Export PNG does (atomically); fails for a panel without one.
    Result<PlotSize> export_plot(PanelId panel, const std::string& path) const {
        return m_plots.export_png(panel, path, preview(), m_playback.frame());
    }
    // Where the plot of `panel` was last drawn (app/plots_window.h geometry).
    std::string plot_geometry(PanelId panel) const { return m_plots.geometry(panel); }

    // Files (app_files.cpp): the menu bar, the file browser, drag and drop, recent files, export.
    // The app remembers `settings`; with a path, each change (a file opened, the last folder)
    // is written back there at once. An empty path keeps them in memory (screenshots).
    void use_settings(AppSettings settings, std::string path);
    const AppSettings& settings() const { return m_settings; }
    // Shows and hides the panels as the settings remember (the window; scripts keep the defaults).
    void show_panels_as_remembered();
    // Stores the window placement and the panels shown, and writes the settings.
    Status save_settings_now(const WindowPlacement& window);
    // Opens as File > Open... does: on success the file goes first in the recent list and the
    // menu bar notes it (and the importer's warnings, e.g. a dropped rest frame); on failure the
    // error popup shows why and the document stays as it was.
    Status open_from_ui(const std::string& path, bool play = true);
    // File > Recent files: like open_from_ui; an entry whose file is gone leaves the list.
    Status open_recent(const std::string& path);
    // Drag and drop: the first file that opens, the others reported (app/model/open_files.h).
    DropOutcome open_dropped(const std::vector<std::string>& paths);
    // Notes a file the editor opened directly (a script's open) as the UI would.
    void remember_opened(const std::string& path);
    // File > Export...: writes the clip or the synthesized walk; the menu bar notes the outcome.
    Result<std::string> export_motion(const ExportRequest& request);
    // File > Quit (Ctrl+Q) was chosen.
    bool quit_requested() const { return m_quit; }
    // The error popup's message ("" when none is up), and its OK button.
    const std::string& error_message() const { return m_error_popup.message(); }
    void dismiss_error() { m_error_popup.dismiss(); }
    // The menu bar's note on the last file action.
    const std::string& file_note() const { return m_file_note; }

    // GL errors of the last display() (empty when clean).
    const std::string& gl_errors() const { return m_renderer.gl_errors(); }
    // Triangles of the skeletons the 3D view last rendered.
    long skeleton_triangles() const { return m_renderer.skeleton_triangles(); }

private:
    struct ShownClip {
        std::shared_ptr<const Motion> motion;
        bool in_place = false;
        bool operator==(const ShownClip&) const = default;
    };
    bool modal_open() const {
        return m_error_popup.is_pending() || m_recovery.is_pending() || m_browser.is_open() || m_export.is_open();
    }
    Status request_synthesis();
    void update_synthesis_progress();  // the panel's progress line and its Cancel button
    // Takes a finished preview run, if any: the new walk or the engine's refusal.
    void adopt_synthesis(SynthesisOutcome outcome);
    // Playback spans the longer of the clip and the preview.
    void fit_playback();
    // The menu bar, the file browser and the export dialog, and what their choices do.
    void files_gui();
    void run_menu_choice(const MenuChoice& choice);
    void save_project_from_ui(bool ask_for_path);
    void browse(FileBrowser::Mode mode, std::string title, std::vector<FileFilter> filters, std::string name = "");
    void note_opened(const std::string& path);
    void write_settings();
    std::vector<ViewToggle> view_toggles();
    // The layout the 3D view and its overlay get: left of the plots, or all of it (--panel viewport).
    Layout view_layout(const Layout& layout) const;

    render::SceneRenderer m_renderer;
    Editor m_editor;
    ShownClip m_shown;
    std::unique_ptr<Document> m_document;  // heap: its PoseTrack is large and it is swapped whole
    Playback m_playback;
    ViewportPanel m_viewport;
    TimelinePanel m_timeline;
    HistoryPanel m_history;
    ErrorPopup m_error_popup;
    RecoveryPopup m_recovery;
    std::string m_note = "No motion loaded.";
    SynthesisPanel m_synthesis_panel;
    SynthesisStatus m_synthesis_status;
    std::unique_ptr<Document> m_preview;
    unsigned long long m_requested_revision = ~0ull;  // editor revision of the last request
    const Motion* m_requested_clip = nullptr;
    bool m_live_allowed = false;
    PlotsWindow m_plots;
    bool m_show_plots = true;                     // View > Plots
    std::optional<PanelId> m_solo;                // --panel: the one panel drawn
    unsigned long long m_preview_generation = 0;  // counts adopted previews (the plots' cache key)
    MenuBar m_menu;
    FileBrowser m_browser;
    bool m_browsing_to_save = false;  // the browser picks a project to save, not a file to open
    ExportDialog m_export;
    AppSettings m_settings;
    std::string m_settings_path;  // "" = settings stay in memory
    std::string m_file_note;      // shown in the menu bar
    bool m_show_synthesis = true;
    bool m_quit = false;
    SynthesisJob m_job;  // last: its worker stops before the rest goes
};

// True for a project file name (".json", e.g. walk.motex.json).
bool is_project_path(const std::string& path);

}  // namespace motex::app
