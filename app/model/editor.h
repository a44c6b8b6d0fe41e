#pragma once
// The editing session without any UI: the document state, its undo stack, and the loaded
// clips the state refers to. Panels, keyboard shortcuts and `motex --script` all edit through
// these functions, which validate the input against the loaded clip and then push a command.
// Every failure is a value and leaves the state as it was.
#include <map>
#include <memory>
#include <string>

#include "app/model/command_stack.h"
#include "app/model/document_state.h"
#include "app/model/project_file.h"
#include "app/model/synthesis_job.h"
#include "core/error.h"
#include "core/motion.h"

namespace motex::app {

class Editor {
public:
    const DocumentState& state() const { return m_state; }
    const CommandStack& history() const { return m_history; }
    unsigned long long revision() const { return m_history.revision(); }
    bool is_clean() const { return m_history.is_clean(); }
    // The project file last saved or opened ("" when none).
    const std::string& project_path() const { return m_project_path; }

    // The loaded motion of the current clip as imported (untrimmed, with its root motion);
    // nullptr when there is no clip.
    std::shared_ptr<const Motion> current_motion() const;
    int current_frame_count() const;

    // Loads `path` (any format core reads) and makes it the current clip (undoable). A first
    // frame that is a synthetic rest pose (core/io/motion_file.h) is dropped, as the CLI does;
    // the motion's warnings then say so.
    Status open_clip(const std::string& path);
    // Stride marks of the current clip, in frames of the untrimmed clip.
    Status add_mark(int frame);
    Status remove_mark(int frame);
    // Moves a mark; moves with the same non-zero drag_id (new_drag_id()) merge into one undo step.
    Status move_mark(int from, int to, int drag_id = 0);
    // Replaces the marks by the engine's right-foot touchdowns (clip_strides, core/analysis/strides.h).
    Status detect_marks();
    // Keeps frames first..last (inclusive) of the current clip.
    Status set_trim(int first, int last);
    Status set_in_place(bool in_place);
    // One synthesis parameter by name (core/synth/settings.h set_parameter).
    Status set_parameter(const std::string& name, const std::string& value, int drag_id = 0);

    bool undo();
    bool redo();
    // Undoes or redoes to `position` commands applied (a click in the undo history).
    void go_to_history(size_t position);
    int new_drag_id() { return ++m_last_drag_id; }
    // Makes the current state the clean starting point and forgets the history (the file the
    // app opens at start-up is not an edit to undo or to autosave).
    void start_clean() {
        m_history.clear();
        m_history.mark_clean();
    }

    // Writes the state to `path` (atomically); the state becomes the clean one.
    Status save_project(const std::string& path);
    // Loads a project and every clip in it, checks the marks and trims against the clips, then
    // replaces the state and forgets the history. On failure nothing changes.
    Status open_project(const std::string& path);
    // Takes the state of an autosave (after a crash): loaded like a project, but left unsaved.
    Status recover(const ProjectFile& autosave);

    // The current clip trimmed, with its root's horizontal travel removed when in place.
    Result<Motion> edited_motion() const;
    // The whole current clip as the viewer shows it (in place applied, not trimmed).
    Result<Motion> display_motion() const;
    // What the live preview synthesizes: the current clip trimmed (with its root travel: the
    // in-place flag is for viewing), the state's settings, and the marks inside the trim as
    // stride boundaries when there are at least two (else the engine detects them).
    Result<SynthesisRequest> synthesis_request() const;

private:
    Result<std::shared_ptr<const Motion>> load_clip(const std::string& path);
    Status adopt(const ProjectFile& project, const std::string& file);
    static Error edit_error(const std::string& message);
    Status check_frame(int frame) const;
    void push(std::unique_ptr<Command> command) { m_history.push(std::move(command), m_state); }

    DocumentState m_state;
    CommandStack m_history;
    std::string m_project_path;
    std::map<std::string, std::shared_ptr<const Motion>> m_clips;  // by normalized path
    int m_last_drag_id = 0;
};

// Removes the horizontal travel of the root (root_motion_joint) so the figure walks on the
// spot: its two horizontal position channels stay at their frame-0 values.
void remove_root_travel(Motion& motion);

}  // namespace motex::app
