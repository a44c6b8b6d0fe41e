#pragma once
// Every change to the document is a command on this stack (STYLE.md rule 14): panels and
// the script submit commands, nothing writes into the DocumentState directly.
#include <cstddef>
#include <deque>
#include <memory>
#include <string>

#include "app/model/document_state.h"

namespace motex::app {

class Command {
public:
    virtual ~Command() = default;
    // What the undo history shows ("Add mark at 120").
    virtual std::string name() const = 0;
    // Applies the edit to `state`; revert() exactly undoes it. Both assume `state` is the one
    // the command was made for (the stack guarantees it).
    virtual void apply(DocumentState& state) const = 0;
    virtual void revert(DocumentState& state) const = 0;
    // Folds `next`, submitted right after this command, into this one so that a drag is one
    // undo step. True when it did (then `next` is dropped); the default never merges.
    virtual bool merge(const Command& next) {
        (void)next;
        return false;
    }
};

class CommandStack {
public:
    static constexpr size_t kMaxCommands = 10000;  // older commands are forgotten

    // Applies `command` to `state` and records it; drops everything that could be redone.
    // Merges into the previous command when that one allows it and it is not the saved state.
    void push(std::unique_ptr<Command> command, DocumentState& state);
    // Reverts the last applied command; false when there is none.
    bool undo(DocumentState& state);
    // Re-applies the next undone command; false when there is none.
    bool redo(DocumentState& state);
    // Undoes or redoes until exactly `position` commands are applied (clamped).
    void set_position(size_t position, DocumentState& state);
    // Forgets every command (after opening a project): the state becomes the clean one.
    void clear();

    bool can_undo() const { return m_position > 0; }
    bool can_redo() const { return m_position < m_commands.size(); }
    size_t size() const { return m_commands.size(); }
    size_t position() const { return m_position; }  // commands applied; the rest can be redone
    std::string name(size_t index) const {
        return index < m_commands.size() ? m_commands[index]->name() : std::string();
    }

    // The current state is the saved one (a project was saved or opened).
    void mark_clean() {
        m_clean = m_position;
        m_has_clean = true;
    }
    // No state in the history is saved (a recovered autosave).
    void forget_clean() {
        m_has_clean = false;
        ++m_revision;
    }
    bool is_clean() const { return m_has_clean && m_clean == m_position; }
    // Bumped on every change of the state through the stack (for caches and autosave).
    unsigned long long revision() const { return m_revision; }

private:
    std::deque<std::unique_ptr<Command>> m_commands;
    size_t m_position = 0;
    size_t m_clean = 0;
    bool m_has_clean = true;  // an empty document counts as saved
    unsigned long long m_revision = 0;
};

}  // namespace motex::app
