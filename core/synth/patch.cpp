#include "core/synth/patch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/random.h"
#include "core/synth/join.h"
#include "core/synth/settings.h"

namespace motex {

namespace {

struct Window {
    int clip = 0;
    int start = 0;
    double distance = 0.0;
};

// Local minima (over window starts) within (1 + tolerance) of the best admissible window.
// `admissible(clip, start)` says which windows may be used.
template <class Admissible>
std::vector<Window> near_best_windows(const std::vector<Eigen::VectorXd>& distances, double tolerance,
                                      const Admissible& admissible) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < distances.size(); ++k)
        for (Eigen::Index s = 0; s < distances[k].size(); ++s)
            if (admissible(static_cast<int>(k), static_cast<int>(s))) best = std::min(best, distances[k][s]);
    std::vector<Window> out;
    if (!std::isfinite(best)) return out;
    const double limit = best * (1.0 + std::max(tolerance, 0.0)) + 1e-12;
    for (size_t k = 0; k < distances.size(); ++k) {
        const Eigen::VectorXd& d = distances[k];
        for (Eigen::Index s = 0; s < d.size(); ++s) {
            const int clip = static_cast<int>(k), start = static_cast<int>(s);
            if (d[s] > limit || !admissible(clip, start)) continue;
            const bool left_ok = s == 0 || !admissible(clip, start - 1) || d[s] <= d[s - 1];
            const bool right_ok = s + 1 == d.size() || !admissible(clip, start + 1) || d[s] < d[s + 1];
            if (left_ok && right_ok) out.push_back({clip, start, d[s]});
        }
    }
    return out;
}

Status check_patch_params(const PatchParams& s) {
    if (Status joins = check_join_params(s, 1); !joins) return joins;
    if (s.patch_frames < 1 || s.patch_frames > kMaxSynthesisFrames)
        return engine_error("expected patch_frames in [1, " + std::to_string(kMaxSynthesisFrames) + "], got " +
                            std::to_string(s.patch_frames));
    if (s.min_jump < 0) return engine_error("expected min_jump >= 0, got " + std::to_string(s.min_jump));
    if (!(s.epsilon >= 0.0) || !std::isfinite(s.epsilon))
        return engine_error("expected epsilon >= 0, got " + std::to_string(s.epsilon));
    return Ok{};
}

}  // namespace

Result<MethodOutput> synthesize_patch(const MethodInput& input, const PatchParams& params, RunControl& control) {
    const Skeleton& skeleton = input.skeleton;
    const std::vector<Texture>& inputs = input.textures;
    if (Status ok = check_textures(skeleton, inputs); !ok) return ok.error();
    if (Status ok = check_patch_params(params); !ok) return ok.error();
    const int n = params.overlap;
    const int first_block = std::min(params.frames, n + params.patch_frames);

    // Start: a random block of real frames, drawn uniformly over every admissible start.
    Random random(params.seed);
    std::vector<Window> starts;
    for (size_t k = 0; k < inputs.size(); ++k)
        for (int s = 0; s + first_block <= inputs[k].frame_count(); ++s)
            starts.push_back({static_cast<int>(k), s, 0.0});
    if (starts.empty())
        return engine_error("expected an input clip of at least " + std::to_string(first_block) +
                            " frames (overlap + patch_frames)");
    const Window start = starts[random.index(starts.size())];

    MethodOutput out;
    const int columns = inputs.front().column_count();
    out.values.resize(params.frames, columns);
    out.provenance.allocate(params.frames, columns);  // every row is copied or joined
    copy_input_rows(out, 0, inputs[static_cast<size_t>(start.clip)], start.clip, start.start, first_block);
    out.notes.push_back("start: clip " + std::to_string(start.clip) + " frame " + std::to_string(start.start));

    const Eigen::RowVectorXd weights = texture_column_weights(inputs);
    OverlapSearch search(inputs, weights, n);
    SeamParams seam_params;
    seam_params.blend = params.blend;
    SeamJoiner joiner(skeleton, inputs.front().columns, weights, seam_params);
    const int min_jump = std::max(params.min_jump, 1);

    int built = first_block;
    int last_clip = start.clip, last_frame = start.start + first_block - 1;
    while (built < params.frames) {
        const int need = std::min(params.patch_frames, params.frames - built);
        // The window that would merely continue the tail starts at last_frame - n + 1.
        const int continuation = last_frame - n + 1;
        const auto admissible = [&](int clip, int s) {
            if (s + n + need > inputs[static_cast<size_t>(clip)].frame_count()) return false;
            return clip != last_clip || std::abs(s - continuation) >= min_jump;
        };
        const std::vector<Window> candidates =
            near_best_windows(search.search(out.values.middleRows(built - n, n)), params.epsilon, admissible);
        if (candidates.empty())
            return engine_error("expected an input window of " + std::to_string(n + need) +
                                " frames at least min_jump frames from the tail's own continuation (at output frame " +
                                std::to_string(built) + ")");
        const Window pick = candidates[random.index(candidates.size())];
        const Texture& source = inputs[static_cast<size_t>(pick.clip)];
        const std::vector<int> cuts =
            joiner.join(out, built - n, source.values.middleRows(pick.start, n), pick.clip, pick.start);
        copy_input_rows(out, built, source, pick.clip, pick.start + n, need);
        out.seams.push_back(seam_frame(built - n, cuts));
        out.notes.push_back("piece at " + std::to_string(built - n) + ": clip " + std::to_string(pick.clip) +
                            " frames " + std::to_string(pick.start) + ".." + std::to_string(pick.start + n + need - 1) +
                            " (of " + std::to_string(candidates.size()) + " near-best)");
        built += need;
        last_clip = pick.clip;
        last_frame = pick.start + n + need - 1;
        if (!control.step(built, params.frames)) return cancelled_error();
    }
    return out;
}

}  // namespace motex
