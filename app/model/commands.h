#pragma once
// The document's commands. Each is made from the state it will be applied to and checks
// nothing: the Editor validates user input (frames inside the clip, marks that exist) before
// it makes one, so apply() and revert() are exact inverses.
#include <memory>
#include <string>
#include <vector>

#include "app/model/command_stack.h"

namespace motex::app {

// Marks of clip `clip` (an index into state.clips).
std::unique_ptr<Command> make_add_mark(int clip, int frame);
std::unique_ptr<Command> make_remove_mark(int clip, int frame);
// Moves the mark at `from` to `to`. Consecutive moves with the same non-zero `drag_id`, each
// starting where the last ended, merge into one command (one undo step per mouse drag).
std::unique_ptr<Command> make_move_mark(int clip, int from, int to, int drag_id = 0);
// Replaces all marks (auto-detection), `name` for the history.
std::unique_ptr<Command> make_set_marks(const DocumentState& state, int clip, std::vector<int> marks, std::string name);
// Trim to frames first..last inclusive (last -1 = to the end).
std::unique_ptr<Command> make_set_trim(const DocumentState& state, int clip, int first, int last);
std::unique_ptr<Command> make_set_in_place(const DocumentState& state, bool in_place);
// New synthesis settings after changing `parameter`; consecutive changes of one parameter with
// the same non-zero `drag_id` merge (a slider drag).
std::unique_ptr<Command> make_set_synthesis(const DocumentState& state, std::string parameter,
                                            SynthesisSettings settings, int drag_id = 0);
// Makes `path` (normalized) the current clip, appending it to the clips when it is new.
std::unique_ptr<Command> make_open_clip(const DocumentState& state, std::string path);

}  // namespace motex::app
