#include "app/playback.h"

#include <algorithm>
#include <cmath>

namespace motex::app {

void Playback::reset(int frames, double fps, bool play) {
    m_frames = std::max(frames, 0);
    m_fps = fps > 0.0 ? fps : 30.0;
    m_frame = 0;
    m_since_frame = 0.0;
    m_playing = play && m_frames > 1;
}

void Playback::update(double seconds) {
    if (!m_playing || m_frames < 2) return;
    // A long stall (window dragged, debugger) must not fast-forward through the clip.
    m_since_frame += std::min(seconds, 0.25);
    const double frame_time = 1.0 / m_fps;
    const int advance = int(std::floor(m_since_frame / frame_time));
    if (advance <= 0) return;
    m_since_frame -= advance * frame_time;
    m_frame = (m_frame + advance) % m_frames;
}

void Playback::step(int delta) {
    m_playing = false;
    m_since_frame = 0.0;
    if (m_frames == 0) return;
    m_frame = ((m_frame + delta) % m_frames + m_frames) % m_frames;
}

void Playback::seek(int frame) {
    m_since_frame = 0.0;
    m_frame = m_frames > 0 ? std::clamp(frame, 0, m_frames - 1) : 0;
}

}  // namespace motex::app
