#include "app/panel_id.h"

#include <iterator>

namespace motex::app {

namespace {
constexpr const char* kNames[] = {"frame-image", "provenance", "correlation", "curves", "metrics", "pca", "viewport"};
}

const char* panel_name(PanelId panel) { return kNames[static_cast<int>(panel)]; }

std::optional<PanelId> parse_panel_name(const std::string& name) {
    for (int i = 0; i < int(std::size(kNames)); ++i)
        if (name == kNames[i]) return static_cast<PanelId>(i);
    return std::nullopt;
}

std::string panel_names_text() {
    std::string text;
    for (const char* name : kNames) text += (text.empty() ? "" : ", ") + std::string(name);
    return text;
}

}  // namespace motex::app
