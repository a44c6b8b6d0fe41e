#include "app/model/command_stack.h"

namespace motex::app {

void CommandStack::push(std::unique_ptr<Command> command, DocumentState& state) {
    command->apply(state);
    ++m_revision;
    // Undone commands cannot be redone once history branches; a saved state among them is lost.
    if (m_position < m_commands.size()) {
        m_commands.erase(m_commands.begin() + std::ptrdiff_t(m_position), m_commands.end());
        if (m_has_clean && m_clean > m_position) m_has_clean = false;
    }
    // Merging changes what the top command leads to, so the saved state must not be at the top.
    const bool top_is_saved = m_has_clean && m_clean == m_position;
    if (!m_commands.empty() && !top_is_saved && m_commands.back()->merge(*command)) return;
    m_commands.push_back(std::move(command));
    ++m_position;
    if (m_commands.size() > kMaxCommands) {
        m_commands.pop_front();
        --m_position;
        if (m_has_clean) {
            if (m_clean == 0)
                m_has_clean = false;
            else
                --m_clean;
        }
    }
}

bool CommandStack::undo(DocumentState& state) {
    if (!can_undo()) return false;
    m_commands[--m_position]->revert(state);
    ++m_revision;
    return true;
}

bool CommandStack::redo(DocumentState& state) {
    if (!can_redo()) return false;
    m_commands[m_position++]->apply(state);
    ++m_revision;
    return true;
}

void CommandStack::set_position(size_t position, DocumentState& state) {
    while (m_position > position && undo(state)) {
    }
    while (m_position < position && redo(state)) {
    }
}

void CommandStack::clear() {
    m_commands.clear();
    m_position = 0;
    m_clean = 0;
    m_has_clean = true;
    ++m_revision;
}

}  // namespace motex::app
