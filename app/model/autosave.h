#pragma once
// Autosave: after edits, at most every `interval` seconds, the document state is written
// atomically to one file, so a crash loses at most that much work. On start, an autosave
// newer than the project it came from is offered for recovery; a clean exit removes it.
#include <optional>
#include <string>

#include "app/model/project_file.h"
#include "core/error.h"

namespace motex::app {

// $XDG_STATE_HOME/motex/autosave.motex.json, else ~/.local/state/motex/..., else in the
// working folder.
std::string default_autosave_path();

class Autosave {
public:
    Autosave(std::string path, double interval_seconds) : m_path(std::move(path)), m_interval(interval_seconds) {}

    // Call every frame (and after each script line) with the editor's revision and whether the
    // state is the saved one, `now` in seconds of any steady clock. Writes when the state
    // changed since the last write and `interval` has passed since then; removes the file once
    // the state is clean (saved). Errors are of the write; the next call tries again.
    Status update(const DocumentState& state, unsigned long long revision, bool clean, const std::string& project_path,
                  double now);
    // Deletes the autosave file. Missing is fine.
    void remove();
    // At a clean exit: deletes the autosave only when this session wrote or claimed it, so a
    // session that did not recover a crash's autosave leaves it for the next one.
    void remove_own() {
        if (m_owned) remove();
    }
    // This session took over the autosave (recovered it): it is ours to remove.
    void claim() { m_owned = true; }
    // Another session's autosave is waiting to be recovered: this one never writes over it
    // (its own edits then go unsaved until that one is recovered or discarded).
    void leave_alone() { m_leave_alone = true; }

    const std::string& path() const { return m_path; }
    int writes() const { return m_writes; }

private:
    std::string m_path;
    double m_interval;
    unsigned long long m_written_revision = 0;  // revision 0 is the untouched start state
    double m_last_write = -1e300;
    int m_writes = 0;
    bool m_owned = false;
    bool m_leave_alone = false;
};

// The autosave at `path` when it is worth offering: it exists, parses, and is newer than the
// project it was made from (or that project is gone or was never saved). Nothing when there
// is no autosave or it is stale; an error when it exists but is broken.
Result<std::optional<ProjectFile>> find_recovery(const std::string& path);

}  // namespace motex::app
