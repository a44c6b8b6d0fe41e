#include "app/model/commands.h"

#include <algorithm>
#include <filesystem>

namespace motex::app {

namespace {

void insert_mark(std::vector<int>& marks, int frame) {
    const auto at = std::lower_bound(marks.begin(), marks.end(), frame);
    if (at == marks.end() || *at != frame) marks.insert(at, frame);
}

void erase_mark(std::vector<int>& marks, int frame) {
    const auto at = std::lower_bound(marks.begin(), marks.end(), frame);
    if (at != marks.end() && *at == frame) marks.erase(at);
}

std::string file_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

class AddMark final : public Command {
public:
    AddMark(int clip, int frame) : m_clip(clip), m_frame(frame) {}
    std::string name() const override { return "Add mark at " + std::to_string(m_frame); }
    void apply(DocumentState& s) const override { insert_mark(s.clips[m_clip].marks, m_frame); }
    void revert(DocumentState& s) const override { erase_mark(s.clips[m_clip].marks, m_frame); }

private:
    int m_clip, m_frame;
};

class RemoveMark final : public Command {
public:
    RemoveMark(int clip, int frame) : m_clip(clip), m_frame(frame) {}
    std::string name() const override { return "Remove mark at " + std::to_string(m_frame); }
    void apply(DocumentState& s) const override { erase_mark(s.clips[m_clip].marks, m_frame); }
    void revert(DocumentState& s) const override { insert_mark(s.clips[m_clip].marks, m_frame); }

private:
    int m_clip, m_frame;
};

class MoveMark final : public Command {
public:
    MoveMark(int clip, int from, int to, int drag_id) : m_clip(clip), m_from(from), m_to(to), m_drag_id(drag_id) {}
    std::string name() const override { return "Move mark " + std::to_string(m_from) + " to " + std::to_string(m_to); }
    void apply(DocumentState& s) const override { move(s.clips[m_clip].marks, m_from, m_to); }
    void revert(DocumentState& s) const override { move(s.clips[m_clip].marks, m_to, m_from); }
    bool merge(const Command& next) override {
        const auto* move_next = dynamic_cast<const MoveMark*>(&next);
        if (m_drag_id == 0 || move_next == nullptr || move_next->m_drag_id != m_drag_id ||
            move_next->m_clip != m_clip || move_next->m_from != m_to)
            return false;
        m_to = move_next->m_to;
        return true;
    }

private:
    static void move(std::vector<int>& marks, int from, int to) {
        erase_mark(marks, from);
        insert_mark(marks, to);
    }
    int m_clip, m_from, m_to, m_drag_id;
};

class SetMarks final : public Command {
public:
    SetMarks(int clip, std::vector<int> before, std::vector<int> after, std::string name)
        : m_clip(clip), m_before(std::move(before)), m_after(std::move(after)), m_name(std::move(name)) {}
    std::string name() const override { return m_name; }
    void apply(DocumentState& s) const override { s.clips[m_clip].marks = m_after; }
    void revert(DocumentState& s) const override { s.clips[m_clip].marks = m_before; }

private:
    int m_clip;
    std::vector<int> m_before, m_after;
    std::string m_name;
};

class SetTrim final : public Command {
public:
    SetTrim(int clip, const ClipState& before, int first, int last)
        : m_clip(clip),
          m_before_first(before.trim_first),
          m_before_last(before.trim_last),
          m_first(first),
          m_last(last) {}
    std::string name() const override {
        return "Trim to " + std::to_string(m_first) + ".." + (m_last < 0 ? std::string("end") : std::to_string(m_last));
    }
    void apply(DocumentState& s) const override { set(s.clips[m_clip], m_first, m_last); }
    void revert(DocumentState& s) const override { set(s.clips[m_clip], m_before_first, m_before_last); }

private:
    static void set(ClipState& clip, int first, int last) {
        clip.trim_first = first;
        clip.trim_last = last;
    }
    int m_clip, m_before_first, m_before_last, m_first, m_last;
};

class SetInPlace final : public Command {
public:
    SetInPlace(bool before, bool after) : m_before(before), m_after(after) {}
    std::string name() const override { return m_after ? "In place on" : "In place off"; }
    void apply(DocumentState& s) const override { s.in_place = m_after; }
    void revert(DocumentState& s) const override { s.in_place = m_before; }

private:
    bool m_before, m_after;
};

class SetSynthesis final : public Command {
public:
    SetSynthesis(std::string parameter, SynthesisSettings before, SynthesisSettings after, int drag_id)
        : m_parameter(std::move(parameter)),
          m_before(std::move(before)),
          m_after(std::move(after)),
          m_drag_id(drag_id) {}
    std::string name() const override { return "Set " + m_parameter; }
    void apply(DocumentState& s) const override { s.synthesis = m_after; }
    void revert(DocumentState& s) const override { s.synthesis = m_before; }
    bool merge(const Command& next) override {
        const auto* set_next = dynamic_cast<const SetSynthesis*>(&next);
        if (m_drag_id == 0 || set_next == nullptr || set_next->m_drag_id != m_drag_id ||
            set_next->m_parameter != m_parameter)
            return false;
        m_after = set_next->m_after;
        return true;
    }

private:
    std::string m_parameter;
    SynthesisSettings m_before, m_after;
    int m_drag_id;
};

class OpenClip final : public Command {
public:
    OpenClip(const DocumentState& s, std::string path)
        : m_before_current(s.current), m_index(s.find_clip(path)), m_path(std::move(path)) {
        m_appends = m_index < 0;
        if (m_appends) m_index = int(s.clips.size());
    }
    std::string name() const override { return "Open " + file_name(m_path); }
    void apply(DocumentState& s) const override {
        if (m_appends) s.clips.push_back(ClipState{m_path, {}, 0, -1});
        s.current = m_index;
    }
    void revert(DocumentState& s) const override {
        if (m_appends) s.clips.pop_back();
        s.current = m_before_current;
    }

private:
    int m_before_current, m_index;
    std::string m_path;
    bool m_appends = false;
};

}  // namespace

std::unique_ptr<Command> make_add_mark(int clip, int frame) { return std::make_unique<AddMark>(clip, frame); }
std::unique_ptr<Command> make_remove_mark(int clip, int frame) { return std::make_unique<RemoveMark>(clip, frame); }
std::unique_ptr<Command> make_move_mark(int clip, int from, int to, int drag_id) {
    return std::make_unique<MoveMark>(clip, from, to, drag_id);
}
std::unique_ptr<Command> make_set_marks(const DocumentState& state, int clip, std::vector<int> marks,
                                        std::string name) {
    return std::make_unique<SetMarks>(clip, state.clips[clip].marks, std::move(marks), std::move(name));
}
std::unique_ptr<Command> make_set_trim(const DocumentState& state, int clip, int first, int last) {
    return std::make_unique<SetTrim>(clip, state.clips[clip], first, last);
}
std::unique_ptr<Command> make_set_in_place(const DocumentState& state, bool in_place) {
    return std::make_unique<SetInPlace>(state.in_place, in_place);
}
std::unique_ptr<Command> make_set_synthesis(const DocumentState& state, std::string parameter,
                                            SynthesisSettings settings, int drag_id) {
    return std::make_unique<SetSynthesis>(std::move(parameter), state.synthesis, std::move(settings), drag_id);
}
std::unique_ptr<Command> make_open_clip(const DocumentState& state, std::string path) {
    return std::make_unique<OpenClip>(state, std::move(path));
}

}  // namespace motex::app
