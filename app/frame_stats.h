#pragma once
// What the frame-time measurements print (--benchmark offscreen, --play-for in the window):
// the wall time per frame and how the 3D view rendered, over the whole run and over the
// frames after its render quality last changed (steady playback).
#include <map>
#include <string>
#include <vector>

#include "render/resolution_controller.h"

namespace motex::app {

class FrameLog {
public:
    // One frame of `milliseconds` wall time, after which the view's last picture had `quality`.
    void add(double milliseconds, const render::RenderQuality& quality);
    // "wall 15.2 ms per frame (65.8 fps), p95 18.1 ms; the last 380 frames (after the last change
    // of scale): wall 14.9 ms per frame, p95 17.8 ms"
    std::string summary() const;
    int frames() const { return int(m_ms.size()); }

private:
    std::vector<double> m_ms;
    render::RenderQuality m_last_quality;
    size_t m_settled_from = 0;  // the first frame after the last change of quality
};

// "0.5 no MSAA x 40, 0.5 x 57, 1 x 3": how many frames the 3D view rendered at each quality.
std::string render_counts_text(const std::map<render::RenderQuality, int>& counts);

// The counts in `after` that are not in `before`, the zero ones dropped.
std::map<render::RenderQuality, int> counts_since(const std::map<render::RenderQuality, int>& before,
                                                  std::map<render::RenderQuality, int> after);

}  // namespace motex::app
