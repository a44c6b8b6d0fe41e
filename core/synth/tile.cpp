#include "core/synth/tile.h"

#include <algorithm>
#include <random>
#include <string>

#include "core/analysis/contacts.h"
#include "core/analysis/feet.h"
#include "core/fk.h"
#include "core/synth/patch.h"

namespace motex {

namespace {

Error fail(const std::string& message) { return make_error("", message); }

std::string check_boundaries(const std::vector<int>& marks, int frames, size_t clip) {
    const std::string which = "clip " + std::to_string(clip + 1);
    for (size_t i = 0; i < marks.size(); ++i) {
        if (marks[i] < 0 || marks[i] >= frames)
            return "expected stride boundaries of " + which + " in [0, " + std::to_string(frames) + "), got " +
                   std::to_string(marks[i]);
        if (i > 0 && marks[i] <= marks[i - 1]) return "expected ascending stride boundaries in " + which;
    }
    return {};
}

// Stride indices to place until `frames` frames are covered.
std::vector<int> stride_sequence(const std::vector<PlacedStride>& strides, const SynthesisSettings& settings,
                                 std::mt19937_64& rng) {
    std::vector<int> sequence;
    long long covered = 0;
    for (size_t i = 0; covered < settings.frames; ++i) {
        int next = 0;
        if (!settings.stride_order.empty()) {
            next = settings.stride_order[i % settings.stride_order.size()];
        } else if (strides.size() > 1) {
            // Uniform over all strides but the previous one.
            const int count = static_cast<int>(strides.size());
            next = std::uniform_int_distribution<int>(0, sequence.empty() ? count - 1 : count - 2)(rng);
            if (!sequence.empty() && next >= sequence.back()) ++next;
        }
        sequence.push_back(next);
        covered += strides[static_cast<size_t>(next)].stride.length();
    }
    return sequence;
}

void copy_rows(MethodOutput& out, int row, const Texture& input, int clip, int first, int count) {
    if (count <= 0) return;
    out.values.middleRows(row, count) = input.values.middleRows(first, count);
    for (int i = 0; i < count; ++i) {
        out.provenance.clip.row(row + i).setConstant(clip);
        out.provenance.frame.row(row + i).setConstant(first + i);
    }
}

}  // namespace

Result<std::vector<std::vector<Stride>>> clip_strides(const std::vector<Motion>& clips,
                                                      const std::vector<std::vector<int>>& boundaries) {
    std::vector<std::vector<Stride>> out;
    if (!boundaries.empty()) {
        if (boundaries.size() != clips.size())
            return fail("expected stride boundaries for " + std::to_string(clips.size()) + " clips, got " +
                        std::to_string(boundaries.size()));
        for (size_t k = 0; k < clips.size(); ++k) {
            if (const std::string problem = check_boundaries(boundaries[k], clips[k].frame_count(), k);
                !problem.empty())
                return fail(problem);
            out.push_back(strides_from_boundaries(boundaries[k]));
        }
        return out;
    }
    for (const Motion& clip : clips) {
        Result<Feet> feet = find_feet(clip.skeleton);
        if (!feet) return feet.error();
        const PoseTrack poses = forward_kinematics(clip);
        out.push_back(strides_from_boundaries(stride_boundaries(detect_contacts(clip, poses, *feet))));
    }
    return out;
}

Result<std::vector<PlacedStride>> number_strides(const std::vector<Texture>& inputs,
                                                 const std::vector<std::vector<Stride>>& strides) {
    if (strides.size() != inputs.size())
        return fail("expected strides for " + std::to_string(inputs.size()) + " clips, got " +
                    std::to_string(strides.size()));

    std::vector<PlacedStride> all;
    for (size_t k = 0; k < strides.size(); ++k)
        for (const Stride& s : strides[k]) {
            if (s.first < 0 || s.last < s.first || s.last >= inputs[k].frame_count())
                return fail("expected strides inside clip " + std::to_string(k + 1) + " (" +
                            std::to_string(inputs[k].frame_count()) + " frames), got " + std::to_string(s.first) +
                            ".." + std::to_string(s.last));
            all.push_back({static_cast<int>(k), s});
        }
    if (all.empty()) return fail("expected at least one whole stride in the input clips");
    return all;
}

Result<MethodOutput> synthesize_tile(const Skeleton& skeleton, const std::vector<Texture>& inputs,
                                     const std::vector<std::vector<Stride>>& strides,
                                     const SynthesisSettings& settings) {
    if (const std::string problem = check_textures(skeleton, inputs); !problem.empty()) return fail(problem);
    if (settings.frames < 1 || settings.frames > kMaxSynthesisFrames)
        return fail("expected frames in [1, " + std::to_string(kMaxSynthesisFrames) + "], got " +
                    std::to_string(settings.frames));
    if (settings.overlap < 0 || settings.overlap > kMaxOverlapFrames)
        return fail("expected overlap in [0, " + std::to_string(kMaxOverlapFrames) + "], got " +
                    std::to_string(settings.overlap));
    if (settings.blend < 0) return fail("expected blend >= 0, got " + std::to_string(settings.blend));
    Result<std::vector<PlacedStride>> numbered = number_strides(inputs, strides);
    if (!numbered) return numbered.error();
    const std::vector<PlacedStride>& all = *numbered;
    for (int index : settings.stride_order)
        if (index < 0 || index >= static_cast<int>(all.size()))
            return fail("expected stride indices in [0, " + std::to_string(all.size()) + ") in stride_order, got " +
                        std::to_string(index));

    std::mt19937_64 rng(settings.seed);
    const std::vector<int> sequence = stride_sequence(all, settings, rng);

    MethodOutput out;
    const int columns = inputs.front().column_count();
    out.values.resize(settings.frames, columns);
    out.provenance.resize(settings.frames, columns);
    const Eigen::RowVectorXd weights = texture_column_weights(inputs);
    SeamParams seam_params;
    seam_params.blend = settings.blend;
    SeamJoiner joiner(skeleton, inputs.front().columns, weights, seam_params);

    std::string order_note = "stride order";
    int built = 0;
    const PlacedStride* previous = nullptr;
    for (size_t i = 0; i < sequence.size(); ++i) {
        const PlacedStride& next = all[static_cast<size_t>(sequence[i])];
        const Texture& input = inputs[static_cast<size_t>(next.clip)];
        const int length = std::min(next.stride.length(), settings.frames - built);
        order_note += (i == 0 ? " " : ",") + std::to_string(sequence[i]);
        int copied = 0;  // rows of this stride already written by the join
        if (previous != nullptr) {
            const Texture& before = inputs[static_cast<size_t>(previous->clip)];
            const int room_before = std::min({settings.overlap, next.stride.first, built});
            const int room_after =
                std::min({settings.overlap, before.frame_count() - 1 - previous->stride.last, length});
            std::vector<int> cuts;
            if (room_before >= settings.overlap || room_before >= room_after) {
                // Overlap on the built tail: the frames just before B's start replace its end.
                const int n = room_before;
                cuts = joiner.join(out, built - n, input.values.middleRows(next.stride.first - n, n), next.clip,
                                   next.stride.first - n);
                if (n > 0) out.seams.push_back(seam_frame(built - n, cuts));
            } else {
                // Overlap on B's first frames: A continues past its end there, then cuts over.
                const int n = room_after;
                copy_rows(out, built, before, previous->clip, previous->stride.last + 1, n);
                cuts = joiner.join(out, built, input.values.middleRows(next.stride.first, n), next.clip,
                                   next.stride.first);
                out.seams.push_back(seam_frame(built, cuts));
                copied = n;
            }
        }
        copy_rows(out, built + copied, input, next.clip, next.stride.first + copied, length - copied);
        built += length;
        previous = &next;
    }
    out.notes.push_back(order_note);
    return out;
}

}  // namespace motex
