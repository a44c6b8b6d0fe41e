#pragma once
// File > Export...: a modal that picks what to write (the clip as edited, or the synthesized
// walk), the format (.glb, .gltf, .bvh) and the path (typed, or chosen with the file
// browser), then writes it through core's save_motion (atomic) and says whether that worked.
#include <optional>
#include <string>

#include "app/file_browser.h"
#include "app/model/export_request.h"

namespace motex::app {

class ExportDialog {
public:
    // Shows the dialog from the next gui() on, proposing `folder`/`stem` + the format's extension.
    void open(const std::string& folder, const std::string& stem, bool has_synthesis);
    bool is_open() const { return m_visible; }
    // Draws the dialog while open. Returns a request once, when the user presses Export; the
    // caller runs it and hands the outcome back with show_result.
    std::optional<ExportRequest> gui(bool has_synthesis);
    // The line under the buttons: "wrote ..." or why the export failed.
    void show_result(const Result<std::string>& result);

private:
    void format_row();

    ExportSource m_source = ExportSource::Original;
    ExportFormat m_format = ExportFormat::Glb;
    std::string m_path;
    std::string m_result;
    bool m_failed = false;
    bool m_visible = false;
    bool m_pending_open = false;
    FileBrowser m_browser;
};

}  // namespace motex::app
