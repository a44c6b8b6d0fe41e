#pragma once
// On start, when an autosave newer than its project exists (the app crashed or was killed),
// a modal asks whether to recover it. Recover takes over its state (unsaved); Discard
// deletes the autosave.
#include <optional>
#include <string>

#include "app/model/editor.h"
#include "app/model/project_file.h"

namespace motex::app {

class RecoveryPopup {
public:
    void offer(ProjectFile autosave, std::string path);
    // Until the user has chosen; the app does not autosave meanwhile (that would overwrite it).
    bool is_pending() const { return m_autosave.has_value(); }
    // Fails when the chosen autosave could not be loaded (a clip is gone); the popup closes.
    Status gui(Editor& editor);

private:
    std::optional<ProjectFile> m_autosave;
    std::string m_path;
    bool m_opened = false;
};

}  // namespace motex::app
