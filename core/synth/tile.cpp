#include "core/synth/tile.h"

#include <algorithm>
#include <string>

#include "core/random.h"
#include "core/synth/join.h"
#include "core/synth/settings.h"

namespace motex {

namespace {

// Stride indices to place until `frames` frames are covered.
std::vector<int> stride_sequence(const std::vector<PlacedStride>& strides, const TileParams& params, Random& random) {
    std::vector<int> sequence;
    long long covered = 0;
    for (size_t i = 0; covered < params.frames; ++i) {
        int next = 0;
        if (!params.stride_order.empty()) {
            next = params.stride_order[i % params.stride_order.size()];
        } else if (strides.size() > 1) {
            // Uniform over all strides but the previous one.
            const int count = static_cast<int>(strides.size());
            next = static_cast<int>(random.index(static_cast<size_t>(sequence.empty() ? count : count - 1)));
            if (!sequence.empty() && next >= sequence.back()) ++next;
        }
        sequence.push_back(next);
        covered += strides[static_cast<size_t>(next)].stride.length();
    }
    return sequence;
}

}  // namespace

Result<MethodOutput> synthesize_tile(const MethodInput& input, const TileParams& params, RunControl& control) {
    const Skeleton& skeleton = input.skeleton;
    const std::vector<Texture>& inputs = input.textures;
    if (Status ok = check_textures(skeleton, inputs); !ok) return ok.error();
    if (Status joins = check_join_params(params, 0); !joins) return joins.error();
    Result<std::vector<PlacedStride>> listed = strides_in_clip_order(inputs, input.strides);
    if (!listed) return listed.error();
    const std::vector<PlacedStride>& all = *listed;
    for (int index : params.stride_order)
        if (index < 0 || index >= static_cast<int>(all.size()))
            return engine_error("expected stride indices in [0, " + std::to_string(all.size()) +
                                ") in stride_order, got " + std::to_string(index));

    Random random(params.seed);
    const std::vector<int> sequence = stride_sequence(all, params, random);

    MethodOutput out;
    const int columns = inputs.front().column_count();
    out.values.resize(params.frames, columns);
    out.provenance.allocate(params.frames, columns);  // every row is copied or joined
    const Eigen::RowVectorXd weights = texture_column_weights(inputs);
    SeamParams seam_params;
    seam_params.blend = params.blend;
    SeamJoiner joiner(skeleton, inputs.front().columns, weights, seam_params);

    std::string order_note = "stride order";
    int built = 0;
    const PlacedStride* previous = nullptr;
    for (size_t i = 0; i < sequence.size(); ++i) {
        const PlacedStride& next = all[static_cast<size_t>(sequence[i])];
        const Texture& source = inputs[static_cast<size_t>(next.clip)];
        const int length = std::min(next.stride.length(), params.frames - built);
        order_note += (i == 0 ? " " : ",") + std::to_string(sequence[i]);
        int copied = 0;  // rows of this stride already written by the join
        if (previous != nullptr) {
            const Texture& before = inputs[static_cast<size_t>(previous->clip)];
            const int room_before = std::min({params.overlap, next.stride.first, built});
            const int room_after = std::min({params.overlap, before.frame_count() - 1 - previous->stride.last, length});
            std::vector<int> cuts;
            if (room_before >= params.overlap || room_before >= room_after) {
                // Overlap on the built tail: the frames just before B's start replace its end.
                const int n = room_before;
                cuts = joiner.join(out, built - n, source.values.middleRows(next.stride.first - n, n), next.clip,
                                   next.stride.first - n);
                if (n > 0) out.seams.push_back(seam_frame(built - n, cuts));
            } else {
                // Overlap on B's first frames: A continues past its end there, then cuts over.
                const int n = room_after;
                copy_input_rows(out, built, before, previous->clip, previous->stride.last + 1, n);
                cuts = joiner.join(out, built, source.values.middleRows(next.stride.first, n), next.clip,
                                   next.stride.first);
                out.seams.push_back(seam_frame(built, cuts));
                copied = n;
            }
        }
        copy_input_rows(out, built + copied, source, next.clip, next.stride.first + copied, length - copied);
        built += length;
        previous = &next;
        if (!control.step(built, params.frames)) return cancelled_error();
    }
    out.notes.push_back(order_note);
    return out;
}

}  // namespace motex
