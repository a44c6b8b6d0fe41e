#pragma once
// Novelty (DESIGN.md "Analysis"): how much of an output replays its input verbatim.
#include "core/provenance.h"

namespace motex {

// The longest run of output frames over which every sample advances by one frame in the same
// clip from the previous output frame's sample of its own column (each column replaying its
// own stretch; a replay of one input place is the special case where all columns share it).
// Made samples (-1) break runs. Empty provenance gives 0.
int longest_replay_run(const Provenance& provenance);

}  // namespace motex
