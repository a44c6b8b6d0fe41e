#include "app/model/editor.h"

#include <algorithm>
#include <filesystem>

#include "app/model/commands.h"
#include "core/analysis/strides.h"
#include "core/io/motion_file.h"
#include "core/root_motion.h"

namespace motex::app {

namespace {

// Frame count of `motion` as a check on marks and trims of a clip in a project.
// The error names the project file and the clip.
Status check_clip_edits(const ClipState& clip, int frames, const std::string& file) {
    const std::string last = std::to_string(frames - 1);
    const std::string of_clip = " (clip " + clip.path + ")";
    for (const int mark : clip.marks)
        if (mark >= frames)
            return make_error(file, "expected marks between 0 and " + last + ", got " + std::to_string(mark) + of_clip);
    if (clip.trim_first >= frames || clip.trim_last >= frames)
        return make_error(file, "expected a trim inside frames 0 to " + last + ", got " +
                                    std::to_string(clip.trim_first) + ".." + std::to_string(clip.trim_last) + of_clip);
    return Ok{};
}

}  // namespace

std::shared_ptr<const Motion> Editor::current_motion() const {
    const ClipState* clip = m_state.current_clip();
    if (clip == nullptr) return nullptr;
    const auto it = m_clips.find(clip->path);
    return it == m_clips.end() ? nullptr : it->second;
}

int Editor::current_frame_count() const {
    const std::shared_ptr<const Motion> motion = current_motion();
    return motion ? motion->frame_count() : 0;
}

Result<std::shared_ptr<const Motion>> Editor::load_clip(const std::string& path) {
    if (const auto it = m_clips.find(path); it != m_clips.end()) return it->second;
    // Like the CLI: the cgspeed conversions' added T-pose frame is left out, so frame numbers
    // and detected marks match `motex-cli analyze` (the motion's warnings say so).
    LoadOptions options;
    options.drop_synthetic_rest_frame = true;
    Result<Motion> motion = load_motion(path, options);
    if (!motion) return motion.error();
    if (motion->frame_count() == 0) return make_error(path, "expected at least one frame of motion, found none");
    if (Status valid = motion->validate(); !valid) return make_error(path, valid.error().message);
    auto shared = std::make_shared<const Motion>(std::move(*motion));
    m_clips[path] = shared;
    return shared;
}

Error Editor::edit_error(const std::string& message) {
    // No file: the problem is the request, not a file (the caller says which command it was).
    return make_error("", message);
}

Status Editor::check_frame(int frame) const {
    const int frames = current_frame_count();
    if (frames == 0) return edit_error("expected an open clip (open PATH) before editing marks or trims");
    if (frame < 0 || frame >= frames)
        return edit_error("expected a frame between 0 and " + std::to_string(frames - 1) + ", got " +
                          std::to_string(frame));
    return Ok{};
}

Status Editor::open_clip(const std::string& path) {
    const std::string normal = normalized_path(path);
    Result<std::shared_ptr<const Motion>> loaded = load_clip(normal);
    if (!loaded) return loaded.error();
    if (const ClipState* clip = m_state.current_clip(); clip != nullptr && clip->path == normal) return Ok{};
    push(make_open_clip(m_state, normal));
    return Ok{};
}

Status Editor::add_mark(int frame) {
    if (Status ok = check_frame(frame); !ok) return ok;
    const std::vector<int>& marks = m_state.current_clip()->marks;
    if (std::binary_search(marks.begin(), marks.end(), frame))
        return edit_error("expected a frame without a mark, but " + std::to_string(frame) + " has one");
    push(make_add_mark(m_state.current, frame));
    return Ok{};
}

Status Editor::remove_mark(int frame) {
    if (Status ok = check_frame(frame); !ok) return ok;
    const std::vector<int>& marks = m_state.current_clip()->marks;
    if (!std::binary_search(marks.begin(), marks.end(), frame))
        return edit_error("expected a marked frame, but " + std::to_string(frame) + " has no mark");
    push(make_remove_mark(m_state.current, frame));
    return Ok{};
}

Status Editor::move_mark(int from, int to, int drag_id) {
    if (Status ok = check_frame(from); !ok) return ok;
    if (Status ok = check_frame(to); !ok) return ok;
    const std::vector<int>& marks = m_state.current_clip()->marks;
    if (!std::binary_search(marks.begin(), marks.end(), from))
        return edit_error("expected a marked frame to move, but " + std::to_string(from) + " has no mark");
    if (from == to) return Ok{};
    if (std::binary_search(marks.begin(), marks.end(), to))
        return edit_error("expected a frame without a mark to move to, but " + std::to_string(to) + " has one");
    push(make_move_mark(m_state.current, from, to, drag_id));
    return Ok{};
}

Status Editor::detect_marks() {
    const std::shared_ptr<const Motion> motion = current_motion();
    if (!motion) return edit_error("expected an open clip (open PATH) before detecting strides");
    Result<std::vector<std::vector<Stride>>> strides = clip_strides({*motion}, {});
    if (!strides) return edit_error("could not detect strides: " + strides.error().message);
    std::vector<int> marks;
    for (const Stride& stride : strides->front()) marks.push_back(stride.first);
    if (!strides->front().empty()) marks.push_back(strides->front().back().last + 1);
    marks.erase(std::remove_if(marks.begin(), marks.end(), [&](int f) { return f < 0 || f >= motion->frame_count(); }),
                marks.end());
    if (marks.empty()) return edit_error("expected right-foot touchdowns to detect strides from, found none");
    if (marks == m_state.current_clip()->marks) return Ok{};
    const std::string name = "Detect strides (" + std::to_string(marks.size()) + " marks)";
    push(make_set_marks(m_state, m_state.current, std::move(marks), name));
    return Ok{};
}

Status Editor::set_trim(int first, int last) {
    if (Status ok = check_frame(first); !ok) return ok;
    if (Status ok = check_frame(last); !ok) return ok;
    if (last < first)
        return edit_error("expected trim FIRST <= LAST, got " + std::to_string(first) + " > " + std::to_string(last));
    // The whole clip is stored as "to the end" so that re-trimming to everything compares equal.
    const int stored_last = last == current_frame_count() - 1 ? -1 : last;
    const ClipState& clip = *m_state.current_clip();
    if (clip.trim_first == first && clip.trim_last == stored_last) return Ok{};
    push(make_set_trim(m_state, m_state.current, first, stored_last));
    return Ok{};
}

Status Editor::set_in_place(bool in_place) {
    if (m_state.in_place != in_place) push(make_set_in_place(m_state, in_place));
    return Ok{};
}

Status Editor::set_parameter(const std::string& name, const std::string& value, int drag_id) {
    SynthesisSettings settings = m_state.synthesis;
    if (Status set = motex::set_parameter(settings, name, value); !set) return set;
    if (settings == m_state.synthesis) return Ok{};
    push(make_set_synthesis(m_state, name, std::move(settings), drag_id));
    return Ok{};
}

bool Editor::undo() { return m_history.undo(m_state); }
bool Editor::redo() { return m_history.redo(m_state); }
void Editor::go_to_history(size_t position) { m_history.set_position(position, m_state); }

Status Editor::save_project(const std::string& path) {
    const std::string normal = normalized_path(path);
    if (Status saved = app::save_project(m_state, normal); !saved) return saved;
    m_project_path = normal;
    m_history.mark_clean();
    return Ok{};
}

Status Editor::adopt(const ProjectFile& project, const std::string& file) {
    // Load everything first: a project with a missing clip must not replace the open document.
    std::map<std::string, std::shared_ptr<const Motion>> loaded;
    for (const ClipState& clip : project.state.clips) {
        Result<std::shared_ptr<const Motion>> motion = load_clip(clip.path);
        if (!motion) return make_error(file, "expected the project's clips to load: " + motion.error().to_string());
        if (Status edits = check_clip_edits(clip, (*motion)->frame_count(), file); !edits) return edits;
        loaded[clip.path] = *motion;
    }
    m_clips = std::move(loaded);
    m_state = project.state;
    m_history.clear();
    return Ok{};
}

Status Editor::open_project(const std::string& path) {
    Result<ProjectFile> project = load_project(path);
    if (!project) return project.error();
    if (Status adopted = adopt(*project, path); !adopted) return adopted;
    m_project_path = normalized_path(path);
    m_history.mark_clean();
    return Ok{};
}

Status Editor::recover(const ProjectFile& autosave) {
    if (Status adopted = adopt(autosave, "autosave"); !adopted) return adopted;
    m_project_path = autosave.autosave_of;
    m_history.forget_clean();  // the recovered edits are in no saved file yet
    return Ok{};
}

Result<Motion> Editor::display_motion() const {
    const std::shared_ptr<const Motion> motion = current_motion();
    if (!motion) return make_error("", "expected an open clip (open PATH)");
    Motion out = *motion;
    if (m_state.in_place) remove_root_travel(out);
    return out;
}

Result<Motion> Editor::edited_motion() const {
    Result<Motion> motion = display_motion();
    if (!motion) return motion;
    const ClipState& clip = *m_state.current_clip();
    const int first = clip.trim_first, last = clip.trim_end(motion->frame_count());
    if (first > 0 || last < motion->frame_count() - 1) {
        FrameImage kept = motion->frames.middleRows(first, last - first + 1);
        motion->frames = std::move(kept);
    }
    return motion;
}

Result<SynthesisRequest> Editor::synthesis_request() const {
    const std::shared_ptr<const Motion> motion = current_motion();
    if (!motion) return edit_error("expected a clip to synthesize from: open one first");
    const ClipState& clip = *m_state.current_clip();
    const int first = clip.trim_first, last = clip.trim_end(motion->frame_count());
    SynthesisRequest request;
    request.settings = m_state.synthesis;
    if (first > 0 || last < motion->frame_count() - 1) {
        auto trimmed = std::make_shared<Motion>(*motion);
        FrameImage kept = motion->frames.middleRows(first, last - first + 1);
        trimmed->frames = std::move(kept);
        request.clips.push_back(std::move(trimmed));
    } else {
        request.clips.push_back(motion);
    }
    std::vector<int> boundaries;
    for (int mark : clip.marks)
        if (mark >= first && mark <= last) boundaries.push_back(mark - first);
    if (boundaries.size() >= 2) request.settings.boundaries = {boundaries};
    return request;
}

void remove_root_travel(Motion& motion) {
    if (motion.frame_count() == 0) return;
    const int joint = root_motion_joint(motion);
    const ChannelType horizontal[2] = {ChannelType::Xposition,
                                       motion.up_axis == UpAxis::Z ? ChannelType::Yposition : ChannelType::Zposition};
    for (const ChannelType channel : horizontal) {
        const int c = motion.column_of(joint, channel);
        if (c >= 0) motion.frames.col(c).setConstant(motion.frames(0, c));
    }
}

}  // namespace motex::app
