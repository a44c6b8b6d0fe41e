#include "app/model/autosave.h"

#include <cstdlib>
#include <filesystem>

namespace motex::app {

namespace fs = std::filesystem;

std::string default_autosave_path() {
    const char* state_home = std::getenv("XDG_STATE_HOME");
    const char* home = std::getenv("HOME");
    fs::path folder;
    if (state_home != nullptr && *state_home != '\0')
        folder = fs::path(state_home) / "motex";
    else if (home != nullptr && *home != '\0')
        folder = fs::path(home) / ".local" / "state" / "motex";
    else
        folder = fs::current_path();
    return (folder / "autosave.motex.json").string();
}

Status Autosave::update(const DocumentState& state, unsigned long long revision, bool clean,
                        const std::string& project_path, double now) {
    if (m_leave_alone || revision == m_written_revision) return Ok{};
    if (clean) {
        // The saved project holds exactly this state: nothing to recover.
        remove();
        m_written_revision = revision;
        return Ok{};
    }
    if (now - m_last_write < m_interval) return Ok{};
    std::error_code ec;
    fs::create_directories(fs::path(m_path).parent_path(), ec);
    if (Status saved = save_project(state, m_path, project_path); !saved) return saved;
    m_written_revision = revision;
    m_last_write = now;
    ++m_writes;
    m_owned = true;
    return Ok{};
}

void Autosave::remove() {
    std::error_code ec;
    fs::remove(m_path, ec);
}

Result<std::optional<ProjectFile>> find_recovery(const std::string& path) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return std::optional<ProjectFile>();
    Result<ProjectFile> autosave = load_project(path);
    if (!autosave) return autosave.error();
    if (!autosave->autosave_of.empty() && fs::exists(autosave->autosave_of, ec)) {
        const auto project_time = fs::last_write_time(autosave->autosave_of, ec);
        const auto autosave_time = fs::last_write_time(path, ec);
        if (!ec && project_time > autosave_time) return std::optional<ProjectFile>();
    }
    return std::optional<ProjectFile>(std::move(*autosave));
}

}  // namespace motex::app
