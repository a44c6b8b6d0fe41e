// The App's file actions: the menu bar, the in-app file browser, recent files, drag and drop,
// saving projects and the export dialog. Kept apart from app.cpp, which drives the frame.
#include <imgui.h>

#include <filesystem>

#include "app/app.h"

namespace motex::app {

namespace fs = std::filesystem;

namespace {

constexpr const char* kHistoryPanel = "history";
constexpr const char* kSynthesisPanel = "synthesis";
// The viewport's overlays are remembered with the panels (settings' "panels" map).

std::string settings_key(const OverlaySwitch& overlay) { return "overlay-" + std::string(overlay.name); }

std::string file_name(const std::string& path) { return fs::path(path).filename().string(); }

std::string folder_of(const std::string& path) { return fs::path(normalized_path(path)).parent_path().string(); }

// "07_05.bvh" -> "07_05": the name proposed for a project or an export of the clip.
std::string stem_of(const std::string& path) {
    std::string stem = fs::path(path).stem().string();
    return stem.empty() ? "motion" : stem;
}

}  // namespace

void App::use_settings(AppSettings settings, std::string path) {
    m_settings = std::move(settings);
    m_settings_path = std::move(path);
}

void App::show_panels_as_remembered() {
    const auto shown = [&](const char* panel, bool fallback) {
        const auto it = m_settings.panels.find(panel);
        return it == m_settings.panels.end() ? fallback : it->second;
    };
    m_show_synthesis = shown(kSynthesisPanel, m_show_synthesis);
    OverlayOptions& overlays = m_viewport.overlay_options();
    for (const OverlaySwitch& overlay : overlay_switches())
        overlays.*overlay.shown = shown(settings_key(overlay).c_str(), overlays.*overlay.shown);
    if (shown(kHistoryPanel, m_history.visible()) != m_history.visible()) m_history.toggle();
}

Status App::save_settings_now(const WindowPlacement& window) {
    m_settings.window = window;
    m_settings.panels[kHistoryPanel] = m_history.visible();
    m_settings.panels[kSynthesisPanel] = m_show_synthesis;
    const OverlayOptions& overlays = m_viewport.overlay_options();
    for (const OverlaySwitch& overlay : overlay_switches())
        m_settings.panels[settings_key(overlay)] = overlays.*overlay.shown;
    if (m_settings_path.empty()) return Ok{};
    return save_settings(m_settings, m_settings_path);
}

void App::write_settings() {
    if (m_settings_path.empty()) return;
    // Not worth a popup: the session goes on, only the next start will not remember this.
    if (Status saved = save_settings(m_settings, m_settings_path); !saved)
        m_file_note = "could not save the settings: " + saved.error().to_string();
}

void App::note_opened(const std::string& path) {
    add_recent_file(m_settings, path);
    m_settings.last_folder = folder_of(path);
    write_settings();
    m_file_note = "opened " + file_name(path);
    if (const std::shared_ptr<const Motion> motion = m_editor.current_motion(); motion && !is_project_path(path)) {
        m_file_note += " (" + std::to_string(motion->frame_count()) + " frames)";
        for (const std::string& warning : motion->warnings) m_file_note += "; " + warning;
    }
}

void App::remember_opened(const std::string& path) { note_opened(path); }

Status App::open_from_ui(const std::string& path, bool play) {
    if (Status opened = open(path, play); !opened) {
        m_file_note = "could not open " + file_name(path);
        return opened;
    }
    note_opened(path);
    return Ok{};
}

Status App::open_recent(const std::string& path) {
    Status opened = open_from_ui(path);
    std::error_code ec;
    if (!opened && !fs::exists(path, ec)) {
        remove_recent_file(m_settings, path);
        write_settings();
    }
    return opened;
}

DropOutcome App::open_dropped(const std::vector<std::string>& paths) {
    // Failures go to one popup listing them all, not one popup per file.
    const auto try_open = [this](const std::string& path) -> Status {
        const bool project = is_project_path(path);
        Status opened = project ? m_editor.open_project(path) : m_editor.open_clip(path);
        if (opened) sync_document(true);
        return opened;
    };
    DropOutcome outcome = open_first_openable(paths, try_open);
    if (!outcome.opened.empty()) note_opened(outcome.opened);
    if (!outcome.failures.empty()) {
        m_error_popup.show(
            outcome.opened.empty() ? "Could not open the dropped files" : "Some dropped files were not opened",
            describe_drop(outcome));
    } else if (!outcome.ignored.empty()) {
        m_file_note += "; one file at a time: " + std::to_string(outcome.ignored.size()) + " left out";
    }
    return outcome;
}

Result<std::string> App::export_motion(const ExportRequest& request) {
    Result<std::string> written = run_export(request, m_editor, m_preview ? &m_preview->motion : nullptr);
    if (written) {
        m_file_note = *written;
        m_settings.last_folder = folder_of(request.path);
        write_settings();
    } else {
        m_file_note = "export failed";
    }
    return written;
}

void App::browse(FileBrowser::Mode mode, std::string title, std::vector<FileFilter> filters, std::string name) {
    const ClipState* clip = m_editor.state().current_clip();
    std::string folder = m_settings.last_folder;
    if (folder.empty() && clip != nullptr) folder = folder_of(clip->path);
    m_browser.open(mode, std::move(title), folder.empty() ? "." : folder, std::move(filters), std::move(name));
}

void App::save_project_from_ui(bool ask_for_path) {
    const ClipState* clip = m_editor.state().current_clip();
    if (clip == nullptr) return;
    if (ask_for_path || m_editor.project_path().empty()) {
        m_browsing_to_save = true;
        const std::string proposed =
            m_editor.project_path().empty() ? stem_of(clip->path) + ".motex.json" : file_name(m_editor.project_path());
        browse(FileBrowser::Mode::Save, "Save project", {{"Projects (.json)", {".json"}}}, proposed);
        return;
    }
    if (Status saved = m_editor.save_project(m_editor.project_path()); !saved) {
        report_error("Could not save the project", saved.error());
        return;
    }
    m_file_note = "saved " + file_name(m_editor.project_path());
}

void App::run_menu_choice(const MenuChoice& choice) {
    switch (choice.action) {
        case MenuAction::None:
            break;
        case MenuAction::Open:
            m_browsing_to_save = false;
            browse(FileBrowser::Mode::Open, "Open", open_filters());
            break;
        case MenuAction::OpenProject:
            m_browsing_to_save = false;
            browse(FileBrowser::Mode::Open, "Open project", {{"Projects (.json)", {".json"}}});
            break;
        case MenuAction::SaveProject:
            save_project_from_ui(false);
            break;
        case MenuAction::SaveProjectAs:
            save_project_from_ui(true);
            break;
        case MenuAction::OpenRecent:
            (void)open_recent(choice.recent_path);
            break;
        case MenuAction::Export: {
            const ClipState* clip = m_editor.state().current_clip();
            if (clip == nullptr) break;
            const std::string folder = m_settings.last_folder.empty() ? folder_of(clip->path) : m_settings.last_folder;
            m_export.open(folder, stem_of(clip->path) + (m_preview ? "_synth" : ""), m_preview != nullptr);
            break;
        }
        case MenuAction::Quit:
            m_quit = true;
            break;
    }
}

std::vector<ViewToggle> App::view_toggles() {
    OverlayOptions& overlays = m_viewport.overlay_options();
    std::vector<ViewToggle> toggles{{"Synthesis", nullptr, &m_show_synthesis}, {"Plots", nullptr, &m_show_plots}};
    for (const OverlaySwitch& overlay : overlay_switches())
        toggles.push_back({overlay.label.data(), nullptr, &(overlays.*overlay.shown)});
    return toggles;
}

void App::files_gui() {
    bool history = m_history.visible();
    std::vector<ViewToggle> toggles = view_toggles();
    toggles.push_back({"Undo history", "Ctrl+H", &history});
    const bool has_clip = m_editor.state().current_clip() != nullptr;
    run_menu_choice(m_menu.gui(m_settings.recent_files, has_clip, toggles, m_file_note));
    if (history != m_history.visible()) m_history.toggle();

    const bool was_browsing = m_browser.is_open();
    const std::optional<std::string> chosen = m_browser.gui();
    if (was_browsing && !m_browser.is_open() && m_browser.folder() != m_settings.last_folder) {
        m_settings.last_folder = m_browser.folder();  // where the next browse starts, also after Cancel
        write_settings();
    }
    if (chosen) {
        if (m_browsing_to_save) {
            if (Status saved = m_editor.save_project(*chosen); !saved)
                report_error("Could not save the project", saved.error());
            else
                m_file_note = "saved " + file_name(*chosen);
        } else {
            (void)open_from_ui(*chosen);
        }
    }
    if (std::optional<ExportRequest> request = m_export.gui(m_preview != nullptr))
        m_export.show_result(export_motion(*request));
}

}  // namespace motex::app
