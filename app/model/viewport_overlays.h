#pragma once
// What the viewport's overlays show, computed once per document (no GL): where each foot was
// planted (footprints), where each stride mark lies on the walker's path, which joints get a
// bone trail by default, and which frames a trail spans around the current one. Positions
// are in the motion's own units and axes; the viewer maps them to its render world.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/analysis/feet.h"
#include "core/fk.h"
#include "core/motion.h"

namespace motex::app {

// Which overlays the viewport draws: view settings, not document edits (no undo).
struct OverlayOptions {
    bool trails = true;
    bool contacts = true;
    bool stride_marks = true;
};

// One overlay that can be shown or hidden: by name in the script's set-view and the settings
// file ("overlay-" + name), by label in the View menu.
struct OverlaySwitch {
    std::string_view name;   // "stride-marks"
    std::string_view label;  // "Stride marks"
    bool OverlayOptions::*shown;
};
const std::vector<OverlaySwitch>& overlay_switches();
// The switch called `name`; null when there is none.
const OverlaySwitch* find_overlay_switch(std::string_view name);
// The names as a usage spells them: "trails|contacts|stride-marks".
std::string overlay_switch_usage();
// ... and as an error does: "trails, contacts or stride-marks".
std::string overlay_switch_choices();

enum class FootSide : unsigned char { Left, Right };

// One contact of one foot: frames first..last (inclusive) planted, the foot's mean position
// over them (ankle and toe averaged) and its mean heel-to-toe direction, both horizontal
// (the up component is 0; the direction is unit, or 0 when the skeleton has no toe joint).
struct Footprint {
    FootSide side = FootSide::Left;
    int first = 0;
    int last = 0;
    Vec3 position{0.0};
    Vec3 toe_direction{0.0};
};

// Every contact of both feet (core/analysis/contacts.h detect_contacts), left ones first,
// each in frame order. Empty when the skeleton has no feet (find_feet fails) or the motion
// has no frames; never fails.
std::vector<Footprint> find_footprints(const Motion& motion, const PoseTrack& poses);

// The footprint of `side` that frame `frame` lies in, as an index into `prints`, or -1.
int footprint_at(std::span<const Footprint> prints, FootSide side, int frame);

// A stride mark placed on the ground: the root's horizontal position at the mark's frame and
// the unit horizontal direction it walks there (over about half a second around the frame;
// the whole clip's travel when it stands still there; +X when it never moves).
struct StrideMarkPlace {
    int frame = 0;
    Vec3 position{0.0};
    Vec3 forward{1.0, 0.0, 0.0};
};

// One place per mark that lies inside the motion (others are left out), in mark order.
// The root is core/root_motion.h root_motion_joint (the travelling joint).
std::vector<StrideMarkPlace> place_stride_marks(const Motion& motion, const PoseTrack& poses,
                                                std::span<const int> marks);

// The index i of the stride (marks[i] .. marks[i+1]) that frame `frame` lies in, or -1 before
// the first mark, from the last mark on, or with fewer than two marks. `marks` ascending.
int stride_at(std::span<const int> marks, int frame);

// The joints a trail follows when the user has chosen none: the travelling root and each
// foot's toe (its ankle when it has no toe); only the root when no feet are found.
std::vector<int> default_trail_joints(const Motion& motion);

// The frames a trail around `frame` spans: `before_s` seconds back and `after_s` ahead,
// clamped to the clip (first <= frame <= last when the clip has frames).
struct TrailSpan {
    int first = 0;
    int last = -1;
};
TrailSpan trail_span(int frame, int frame_count, double fps, double before_s = 1.0, double after_s = 0.5);

// Opacity of a trail sample at `sample` for the current frame `frame`, 1 at the current frame
// fading to 0 at the span's ends (seconds before_s back, after_s ahead), 0 outside.
float trail_fade(int sample, int frame, double fps, double before_s = 1.0, double after_s = 0.5);

}  // namespace motex::app
