#include "app/frame_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "core/percentile.h"

namespace motex::app {

namespace {

double mean(const std::vector<double>& values) {
    return values.empty() ? 0.0 : std::accumulate(values.begin(), values.end(), 0.0) / double(values.size());
}

}  // namespace

void FrameLog::add(double milliseconds, const render::RenderQuality& quality) {
    if (!m_ms.empty() && quality != m_last_quality) m_settled_from = m_ms.size();
    m_last_quality = quality;
    m_ms.push_back(milliseconds);
}

std::string FrameLog::summary() const {
    const std::vector<double> settled(m_ms.begin() + std::ptrdiff_t(m_settled_from), m_ms.end());
    const double all_mean = mean(m_ms);
    char text[256];
    std::snprintf(
        text, sizeof text,
        "wall %.2f ms per frame (%.1f fps), p95 %.2f ms; the last %zu frames (after the last change of scale): "
        "wall %.2f ms per frame, p95 %.2f ms",
        all_mean, all_mean > 0.0 ? 1000.0 / all_mean : 0.0, percentile(m_ms, 0.95), settled.size(), mean(settled),
        percentile(settled, 0.95));
    return text;
}

std::string render_counts_text(const std::map<render::RenderQuality, int>& counts) {
    std::string text;
    for (const auto& [quality, count] : counts) {
        char part[64];
        std::snprintf(part, sizeof part, "%s%g%s x %d", text.empty() ? "" : ", ", double(quality.scale),
                      quality.multisampled ? "" : " no MSAA", count);
        text += part;
    }
    return text.empty() ? "none" : text;
}

std::map<render::RenderQuality, int> counts_since(const std::map<render::RenderQuality, int>& before,
                                                  std::map<render::RenderQuality, int> after) {
    for (const auto& [quality, count] : before) after[quality] -= count;
    std::erase_if(after, [](const auto& entry) { return entry.second <= 0; });
    return after;
}

}  // namespace motex::app
