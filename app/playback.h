#pragma once
// Playback state of the timeline: which frame is shown, whether time runs. A view setting,
// not part of the document (no undo).
namespace motex::app {

class Playback {
public:
    // A clip of `frames` frames at `fps`; shows frame 0, paused unless `play`.
    void reset(int frames, double fps, bool play);

    // Advances by `seconds` of wall time when playing, looping at the end.
    void update(double seconds);
    void toggle() { m_playing = !m_playing; }
    void set_playing(bool playing) { m_playing = playing; }
    // Moves by `delta` frames (wrapping) and pauses: stepping is for looking at one frame.
    void step(int delta);
    // Shows `frame` (clamped to the clip), keeping the play state.
    void seek(int frame);

    int frame() const { return m_frame; }
    int frame_count() const { return m_frames; }
    double fps() const { return m_fps; }
    bool playing() const { return m_playing; }
    double time() const { return m_frames > 0 ? m_frame / m_fps : 0.0; }

private:
    int m_frames = 0;
    double m_fps = 30.0;
    int m_frame = 0;
    double m_since_frame = 0.0;  // seconds played since m_frame was shown
    bool m_playing = false;
};

}  // namespace motex::app
