#pragma once
// The editable part of a document as plain data: what a project file stores, what every
// command changes and what undo restores. The loaded motions and everything derived from
// them (FK, the render world) live elsewhere and are rebuilt from this.
#include <filesystem>
#include <string>
#include <vector>

#include "core/synth/synthesis.h"

namespace motex::app {

struct ClipState {
    std::string path;        // absolute, lexically normal
    std::vector<int> marks;  // stride boundaries (right-foot touchdowns), frames, ascending, unique
    int trim_first = 0;      // first frame kept, inclusive
    int trim_last = -1;      // last frame kept, inclusive; -1 = to the end of the clip

    // The trim as an inclusive range inside a clip of `frame_count` frames.
    int trim_end(int frame_count) const { return trim_last < 0 ? frame_count - 1 : trim_last; }
    bool operator==(const ClipState&) const = default;
};

struct DocumentState {
    std::vector<ClipState> clips;
    int current = -1;       // index of the clip shown and edited; -1 when there is none
    bool in_place = false;  // root's horizontal travel removed (view and export)
    // Method and parameters. Its `boundaries` is not used here: the marks of each clip are.
    SynthesisSettings synthesis;

    const ClipState* current_clip() const {
        return current >= 0 && current < int(clips.size()) ? &clips[current] : nullptr;
    }
    ClipState* current_clip() { return current >= 0 && current < int(clips.size()) ? &clips[current] : nullptr; }
    // Index of the clip with `path`, or -1.
    int find_clip(const std::string& path) const;
};

bool operator==(const DocumentState& a, const DocumentState& b);

// The path as the state stores it: absolute and lexically normal.
std::string normalized_path(const std::string& path);
// `path` lexically normal, with one leading slash where it had several: std::filesystem keeps
// a leading "//" (POSIX lets it name another root), Linux reads it as "/", and a clip's path
// must come back from a project's relative form as the same string.
std::string lexically_normal_path(const std::filesystem::path& path);

}  // namespace motex::app
