#pragma once
// The per-sample search of the pixel (core/synth/pixel.h) and joint (core/synth/joint.h)
// methods, written once. Each output frame, every unit (a texture column for pixel, a joint
// for joint) copies the sample of one input frame chosen among the candidates whose
// neighbourhood distance is within (1 + epsilon) of the best; the method supplies only those
// picks (its distance), this search does the rest:
//  - the seed block: n real frames from a seeded random place;
//  - the replay guard (ReplayGuard, core/synth/candidates.h), once per unit and frame;
//  - the choice: a unit whose continuation (the frame after what it copied last) is a pick
//    takes it (coherence, Ashikhmin 2001: without it a unit draws among near-equal
//    neighbouring frames every frame and jitters, every frame a seam); otherwise one seeded
//    draw among the picks;
//  - the transition (core/synth/inertialize.h): when a unit switches source, the gap between
//    the continuation of what it wrote and the new source is carried as an offset on its
//    columns that decays to zero over the transition window; the output is source + offset
//    and the method is told (SampleDistance::sample_moved), so it compares against what is
//    really written;
//  - the run, seam and provenance bookkeeping, and a RunControl step per output frame.
#include <cstdint>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/random.h"
#include "core/synth/candidates.h"
#include "core/synth/inertialize.h"
#include "core/synth/method_output.h"
#include "core/synth/run_control.h"
#include "core/texture.h"

namespace motex {

// The parameters every per-sample search has.
struct SampleSearchParams {
    int frames = 1200;      // output length
    int neighborhood = 20;  // n: previous frames compared; also the seed block's length
    double epsilon = 0.1;   // candidates within (1 + epsilon) of the best are picks
    int max_run = 0;        // consecutive input frames one unit may copy; 0 = half a second
    std::uint64_t seed = 1;
    double transition = 0.0;  // seconds over which a switch's offset decays (input fps); 0 = none
};

// Frames, neighbourhood and epsilon within the limits of core/synth/settings.h, top_k,
// physical_radius and max_run >= 0, transition in 0 .. kMaxTransitionSeconds; the error names the broken rule
// ("expected ...").
Status check_search_params(const SampleSearchParams& params, int top_k, int physical_radius);

// At least one input, every value finite, some input longer than the neighbourhood (the
// methods check their columns themselves).
Status check_search_inputs(const std::vector<Texture>& inputs, int neighborhood);

// What the search knows of one output frame t when it asks a method for its picks: per unit,
// the candidates the replay guard bans ([begin, end)), the stacked row it copied at t - 1 and
// how many consecutive input frames it has copied verbatim (without a transition offset) up
// to there.
struct SearchFrame {
    int t = 0;
    const std::vector<std::pair<int, int>>& banned;
    const std::vector<int>& sources;
    const std::vector<int>& runs;
};

// A method's picks for every unit of one frame.
struct FramePicks {
    std::vector<std::vector<int>> of;  // of[u]: candidates within (1 + epsilon) of u's best allowed, increasing
    std::vector<bool> every_allowed;   // u's distances all tie: every allowed candidate is a pick (of[u] unused)
};

// The method's side of the search.
class SampleDistance {
public:
    virtual ~SampleDistance() = default;
    // Fills picks.of[u] (or sets every_allowed[u]) for every unit of output frame frame.t, from
    // the output before t. Both vectors come sized to the unit count.
    virtual void find_picks(const SearchFrame& frame, FramePicks& picks) = 0;
    // Output frame t of the seed block is stacked row `row`, every column as it is.
    virtual void copy_seed_frame(TextureMatrix& values, int t, int row) = 0;
    // Unit u of output frame t copies its sample of stacked row `row` (frames before t are written).
    virtual void write_sample(TextureMatrix& values, int t, int u, int row) = 0;
    // The transition offset moved unit u of output frame t off the sample write_sample wrote
    // (into a matrix of samples of its own then): `values` is the output, values(t, its
    // columns) what it now holds.
    virtual void sample_moved(const TextureMatrix& /*values*/, int /*t*/, int /*u*/) {}
    // Every unit of output frame t is written (seed block included).
    virtual void frame_written(int /*t*/) {}
};

class SampleSearch {
public:
    // `inputs` (checked by check_search_inputs) are stacked once; unit_columns[u] lists the
    // texture columns of unit u (every column in exactly one unit), whose provenance it sets.
    SampleSearch(const std::vector<Texture>& inputs, std::vector<std::vector<int>> unit_columns,
                 const SampleSearchParams& params);

    const StackedInputs& inputs() const { return m_in; }
    const Candidates& candidates() const { return m_candidates; }
    int run_limit() const { return m_max_run; }
    int transition_frames() const { return m_transition; }

    // Grows params.frames output frames with `distance`'s picks; the notes name the seed block.
    // Fails with cancelled_error() as soon as control.step says stop.
    Result<MethodOutput> run(SampleDistance& distance, RunControl& control);

private:
    void place_seed_block(SampleDistance& distance);
    void ban_replays();
    void choose(int u);
    int continuation_of(int u) const;
    void take(int u, int candidate);
    void commit_frame(SampleDistance& distance, int t);
    void carry_offset(SampleDistance& distance, int t, int u);
    void start_offset(int t, int column, int row);
    // Where the method writes its samples: the output itself without transitions, else their
    // own matrix, so a method continuing a sample (joint's Euler branch) continues its source,
    // not the offset added to it.
    TextureMatrix& samples() { return m_transition > 0 ? m_samples : m_out.values; }
    void set_provenance(int t, int u, int row);

    SampleSearchParams m_params;
    std::vector<std::vector<int>> m_unit_columns;
    int m_units = 0;
    int m_max_run = 1;
    int m_transition = 0;  // frames of each offset's decay; 0 = none
    Random m_random;
    StackedInputs m_in;
    Candidates m_candidates;
    MethodOutput m_out;
    TextureMatrix m_samples;            // with transitions: the samples as the method wrote them, before offsets
    std::vector<int> m_source;          // per unit: stacked row copied last
    std::vector<int> m_run;             // per unit: consecutive input frames copied up to m_source
    std::vector<int> m_chosen;          // per unit: stacked row chosen for this frame
    std::vector<bool> m_switched;       // per unit: this frame's choice does not continue its source
    std::vector<int> m_verbatim;        // per unit: frames of m_run written without an offset, up to m_source
    std::vector<OffsetDecay> m_offset;  // per column: the offset of its unit's last switch
    std::vector<int> m_offset_start;    // per column: the output frame of that switch
    std::vector<ReplayGuard> m_guard;
    std::vector<std::pair<int, int>> m_banned;  // per unit, this frame
    FramePicks m_picks;
    bool m_jumped = false;  // some unit jumped this frame
};

}  // namespace motex
