#pragma once
// The panels `motex --panel NAME` can draw alone (no ImGui here: the command line parses them).
#include <optional>
#include <string>

namespace motex::app {

enum class PanelId { FrameImage, Provenance, Correlation, Curves, Metrics, Pca, Viewport };

// "frame-image", "provenance", "correlation", "curves", "metrics", "pca", "viewport".
const char* panel_name(PanelId panel);
std::optional<PanelId> parse_panel_name(const std::string& name);
// The names joined by ", " (for messages).
std::string panel_names_text();

}  // namespace motex::app
