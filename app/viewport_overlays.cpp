#include "app/viewport_overlays.h"

#include <algorithm>
#include <cmath>

namespace motex::app {

namespace {

constexpr double kTrailBeforeS = 1.0;
constexpr double kTrailAfterS = 0.5;
constexpr float kTrailHalfWidth = 0.008f;  // metres: a thin line at the usual viewing distance
constexpr float kTrailAlpha = 0.85f;
constexpr float kFadedOut = 0.01f;  // samples fainter than this are left out

constexpr float kFootHalfLength = 0.11f;  // metres: about a shoe
constexpr float kFootHalfWidth = 0.045f;
constexpr float kFootAlpha = 0.42f;
constexpr float kPlantedAlpha = 0.85f;  // the footprint the foot is on now
constexpr float kRimWidth = 0.012f;

constexpr float kStrideHalfLength = 0.32f;  // across the path: wider than the feet are apart
constexpr float kStrideHalfWidth = 0.01f;
constexpr float kPoleHeight = 0.32f;
constexpr float kPennantLength = 0.15f;
constexpr float kPennantHalfHeight = 0.045f;

glm::vec4 with_alpha(const glm::vec3& c, float a) { return {c, a}; }

// A horizontal direction of the motion's frame as a unit world x/z vector, or `fallback`.
glm::vec2 world_direction(const Document& doc, const Vec3& direction, glm::vec2 fallback) {
    const glm::vec3 w = doc.frame.to_world(direction);
    const glm::vec2 xz(w.x, w.z);
    const float length = glm::length(xz);
    return length > 1e-6f ? xz / length : fallback;
}

glm::vec2 world_xz(const Document& doc, const Vec3& p, const glm::vec3& offset) {
    const glm::vec3 w = doc.frame.to_world(p) + offset;
    return {w.x, w.z};
}

}  // namespace

void MotionOverlay::clear() {
    m_frames = 0;
    m_prints.clear();
    m_tracks.clear();
}

void MotionOverlay::build(const Document& doc, const glm::vec3& offset, std::span<const int> trail_joints) {
    clear();
    m_frames = std::min(doc.frame_count(), doc.poses.frame_count());
    m_fps = doc.motion.fps;
    for (const Footprint& print : find_footprints(doc.motion, doc.poses))
        m_prints.push_back({print.side, print.first, print.last, world_xz(doc, print.position, offset),
                            world_direction(doc, print.toe_direction, {1.0f, 0.0f})});
    for (const int joint : trail_joints) {
        if (joint < 0 || joint >= doc.poses.joint_count()) continue;
        std::vector<glm::vec3>& track = m_tracks.emplace_back();
        track.reserve(size_t(m_frames));
        for (int t = 0; t < m_frames; ++t)
            track.push_back(doc.frame.to_world(doc.poses.at(t, joint).position) + offset);
    }
}

void MotionOverlay::add_trails(int frame, render::OverlayScene& out) const {
    if (m_frames == 0) return;
    const TrailSpan span = trail_span(frame, m_frames, m_fps, kTrailBeforeS, kTrailAfterS);
    const int current = std::clamp(frame, 0, m_frames - 1);
    for (const std::vector<glm::vec3>& track : m_tracks) {
        out.begin_ribbon();
        for (int t = span.first; t <= span.last; ++t) {
            const float fade = trail_fade(t, current, m_fps, kTrailBeforeS, kTrailAfterS);
            if (fade < kFadedOut && t != current) continue;
            out.add_point({track[size_t(t)], kTrailHalfWidth, with_alpha(overlay_colors::kTrail, kTrailAlpha * fade)});
        }
    }
}

void MotionOverlay::add_footprints(int frame, render::OverlayScene& out) const {
    for (const Print& print : m_prints) {
        const glm::vec3& color = print.side == FootSide::Left ? overlay_colors::kLeftFoot : overlay_colors::kRightFoot;
        const bool planted = print.first <= frame && frame <= print.last;
        render::GroundMark mark;
        mark.center = print.center;
        mark.axis = print.axis;
        mark.half_length = kFootHalfLength;
        mark.half_width = kFootHalfWidth;
        mark.color = with_alpha(color, planted ? kPlantedAlpha : kFootAlpha);
        out.ground_marks.push_back(mark);
        if (!planted) continue;
        // The rim a little outside the print, lighter, so the planted foot stands out.
        mark.half_length += kRimWidth * 1.5f;
        mark.half_width += kRimWidth * 1.5f;
        mark.outline = kRimWidth;
        mark.color = with_alpha(glm::mix(color, glm::vec3(1.0f), 0.55f), 0.9f);
        out.ground_marks.push_back(mark);
    }
}

void ViewportOverlays::set_clip(const Document* doc) {
    std::vector<std::string> chosen;
    for (size_t j = 0; j < m_trail.size() && j < m_joint_names.size(); ++j)
        if (m_trail[j]) chosen.push_back(m_joint_names[j]);
    m_clip = doc;
    m_joint_names.clear();
    m_trail.clear();
    if (doc != nullptr) {
        for (const Joint& joint : doc->motion.skeleton.joints) m_joint_names.push_back(joint.name);
        m_trail.assign(m_joint_names.size(), 0);
        bool kept = false;
        for (const std::string& name : chosen) {
            const auto it = std::find(m_joint_names.begin(), m_joint_names.end(), name);
            if (it == m_joint_names.end()) continue;
            m_trail[size_t(it - m_joint_names.begin())] = 1;
            kept = true;
        }
        if (!kept)
            for (const int j : default_trail_joints(doc->motion)) m_trail[size_t(j)] = 1;
    }
    m_marks.clear();
    m_mark_places.clear();
    rebuild_clip();
    rebuild_preview();  // the preview's trails follow the clip's choice of joints
}

void ViewportOverlays::set_preview(const Document* preview, const glm::vec3& offset) {
    m_preview = preview;
    m_preview_offset = offset;
    rebuild_preview();
}

bool ViewportOverlays::has_trail(int joint) const {
    return joint >= 0 && joint < int(m_trail.size()) && m_trail[size_t(joint)];
}

void ViewportOverlays::set_trail(int joint, bool on) {
    if (joint < 0 || joint >= int(m_trail.size()) || has_trail(joint) == on) return;
    m_trail[size_t(joint)] = on ? 1 : 0;
    rebuild_clip();
    rebuild_preview();
}

std::vector<int> ViewportOverlays::trail_joints() const {
    std::vector<int> joints;
    for (size_t j = 0; j < m_trail.size(); ++j)
        if (m_trail[j]) joints.push_back(int(j));
    return joints;
}

void ViewportOverlays::rebuild_clip() {
    if (m_clip == nullptr) {
        m_clip_overlay.clear();
        return;
    }
    m_clip_overlay.build(*m_clip, glm::vec3(0.0f), trail_joints());
}

void ViewportOverlays::rebuild_preview() {
    if (m_preview == nullptr || m_preview->frame_count() == 0) {
        m_preview_overlay.clear();
        return;
    }
    // The preview is synthesized from the clip, so the same names are the same joints.
    std::vector<int> joints;
    const std::vector<Joint>& preview_joints = m_preview->motion.skeleton.joints;
    for (const int j : trail_joints())
        for (size_t k = 0; k < preview_joints.size(); ++k)
            if (preview_joints[k].name == m_joint_names[size_t(j)]) joints.push_back(int(k));
    m_preview_overlay.build(*m_preview, m_preview_offset, joints);
}

void ViewportOverlays::set_marks(std::span<const int> marks) {
    if (std::equal(marks.begin(), marks.end(), m_marks.begin(), m_marks.end())) return;
    m_marks.assign(marks.begin(), marks.end());
    m_mark_places.clear();
    if (m_clip == nullptr) return;
    for (const StrideMarkPlace& place : place_stride_marks(m_clip->motion, m_clip->poses, m_marks)) {
        const glm::vec2 forward = world_direction(*m_clip, place.forward, {1.0f, 0.0f});
        // The walker's left of `forward` (x/z of up x forward).
        const int index = int(std::lower_bound(m_marks.begin(), m_marks.end(), place.frame) - m_marks.begin());
        m_mark_places.push_back(
            {index, world_xz(*m_clip, place.position, glm::vec3(0.0f)), glm::vec2(forward.y, -forward.x), forward});
    }
}

void ViewportOverlays::add_stride_marks(int frame, render::OverlayScene& out) const {
    const int current = stride_at(m_marks, frame);
    for (size_t i = 0; i < m_mark_places.size(); ++i) {
        const MarkPlace& place = m_mark_places[i];
        const int index = place.index;
        // Mark i starts stride i (the ruler's band i); the last mark starts none.
        const bool starts_stride = size_t(index) + 1 < m_marks.size();
        const bool bounds_current = current >= 0 && (index == current || index == current + 1);
        const float alpha = bounds_current ? 0.95f : 0.6f;

        render::GroundMark line;
        line.center = place.center;
        line.axis = place.across;
        line.half_length = kStrideHalfLength;
        line.half_width = kStrideHalfWidth;
        line.shape = float(render::GroundShape::Rectangle);
        line.color = with_alpha(overlay_colors::kStrideLine, alpha);
        out.ground_marks.push_back(line);

        // A small flag at the line's left end: a pole, and a pennant pointing the way the
        // stride goes, in the colour of its band on the ruler.
        const glm::vec2 foot = place.center + place.across * kStrideHalfLength;
        const glm::vec3 base(foot.x, 0.0f, foot.y), top = base + glm::vec3(0.0f, kPoleHeight, 0.0f);
        out.begin_ribbon();
        out.add_point({base, 0.004f, with_alpha(overlay_colors::kStrideLine, alpha)});
        out.add_point({top, 0.004f, with_alpha(overlay_colors::kStrideLine, alpha)});
        if (!starts_stride) continue;
        const glm::vec3& band = index % 2 == 0 ? overlay_colors::kBandEven : overlay_colors::kBandOdd;
        const glm::vec4 pennant =
            with_alpha(bounds_current && index == current ? glm::mix(band, glm::vec3(1.0f), 0.25f) : band, 0.95f);
        const glm::vec3 along(place.forward.x, 0.0f, place.forward.y);
        const glm::vec3 mid = top - glm::vec3(0.0f, kPennantHalfHeight, 0.0f);
        out.begin_ribbon();
        out.add_point({mid, kPennantHalfHeight, pennant});
        out.add_point({mid + along * kPennantLength, 0.002f, pennant});
    }
}

void ViewportOverlays::build_frame(int frame, const OverlayOptions& options, render::OverlayScene& out) const {
    out.clear();
    if (options.contacts) {
        m_clip_overlay.add_footprints(frame, out);
        m_preview_overlay.add_footprints(frame, out);
    }
    if (options.stride_marks) add_stride_marks(frame, out);
    if (options.trails) {
        m_clip_overlay.add_trails(frame, out);
        m_preview_overlay.add_trails(frame, out);
    }
}

}  // namespace motex::app
