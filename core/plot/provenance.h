#pragma once
// Where a synthesized sample came from, as colours: the provenance view of the app's frame
// image window (patches and seams become visible as changes of hue).
#include "core/plot/colormap.h"
#include "core/plot/pictures.h"
#include "core/provenance.h"

namespace motex {

// The colour of a sample copied from frame `frame` of input `clip`: the hue goes once round
// the colour wheel over `input_frames` (so a verbatim run is a smooth gradient down the rows
// and a jump is a break in it), each further clip a darker shade. A made sample (clip or
// frame < 0: blended, PCA) is dark grey.
Rgb8 provenance_color(int clip, int frame, int input_frames);

// One cell per sample of `provenance` (rows = output frames, first on top; columns = texture
// columns), cell_width x cell_height pixels each (at least 1).
Picture provenance_picture(const Provenance& provenance, int input_frames, int cell_width = 1, int cell_height = 1);

}  // namespace motex
