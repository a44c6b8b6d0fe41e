#pragma once
// The pieces of the per-sample search (core/synth/sample_search.h) of the pixel and joint
// methods: the inputs stacked into one frame list, the candidate frames (input frames with a
// whole neighbourhood before them in their own clip), the seed block's draw, and the run
// limit that keeps a channel from replaying the input verbatim.
#include <utility>
#include <vector>

#include "core/eigen.h"
#include "core/random.h"
#include "core/texture.h"

namespace motex {

// The input clips one after another: stacked row r is frame r - clip_offset[row_clip[r]] of
// clip row_clip[r].
struct StackedInputs {
    std::vector<int> clip_offset;  // first stacked row of each clip
    std::vector<int> row_clip;     // clip of each stacked row
    Eigen::MatrixXd raw;           // rows x columns: the texture values
    Eigen::MatrixXd z;             // rows x columns: each column scaled to unit standard deviation
    Eigen::RowVectorXd mean;       // per column, over all rows
    Eigen::VectorXd scale;         // per column: 1 / standard deviation (1 for a constant column)

    int row_count() const { return static_cast<int>(row_clip.size()); }
    int frame_of(int row) const { return row - clip_offset[static_cast<std::size_t>(row_clip[row])]; }
};

// Stacks `inputs` (same column count, not checked here). A constant column keeps scale 1, so
// its scaled values are all equal and every distance in it is exactly 0.
StackedInputs stack_inputs(const std::vector<Texture>& inputs);

// A run of consecutive candidates from one clip: candidate first_candidate + j is stacked
// row first_row + j.
struct CandidateSegment {
    int first_candidate = 0, first_row = 0, length = 0, clip = 0;
};

// The frames a search may copy: every frame with `neighborhood` frames before it in its clip.
struct Candidates {
    std::vector<int> row;                    // stacked row of candidate k, increasing
    std::vector<int> of_row;                 // stacked row -> its candidate, or -1 (every stacked row)
    std::vector<CandidateSegment> segments;  // one per clip longer than the neighbourhood
    int count() const { return static_cast<int>(row.size()); }
};
Candidates list_candidates(const StackedInputs& stacked, int neighborhood);

// The stacked row where the seed block starts: every start where `block` consecutive frames
// fit in one clip is equally likely (one draw). Some clip must be >= block frames.
int draw_seed_start(Random& random, const StackedInputs& stacked, int block);

// The run limit: max_run when > 0, else half a second at `fps` (at least one frame).
int run_limit(int max_run, double fps);

// Keeps one channel (or unit) from replaying the input. Its neighbourhood is a copy, so the
// continuation of what it copied matches at distance 0: once it has copied `max_run`
// consecutive frames, or reached the last frame of its clip (whose own window then matches
// best, freezing the pose), the place it would continue from is banned for the next
// `neighborhood` frames, the banned place moving on with time, so the channel makes a real
// jump rather than returning a frame later.
class ReplayGuard {
public:
    // Candidates [begin, end) the next pick may not take, given the stacked row copied last
    // (`source`, -1: none) and the length of the run ending there. Call once per output frame.
    // {0, 0} when nothing is banned or nothing else would be left to take.
    std::pair<int, int> banned(const Candidates& candidates, const StackedInputs& stacked, int source, int run,
                               int max_run, int neighborhood);

private:
    int m_center = -1;  // stacked row of the banned continuation now
    int m_clip = -1;
    int m_frames_left = 0;
};

}  // namespace motex
