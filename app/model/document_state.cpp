#include "app/model/document_state.h"

#include <filesystem>

namespace motex::app {

int DocumentState::find_clip(const std::string& path) const {
    for (size_t i = 0; i < clips.size(); ++i)
        if (clips[i].path == path) return int(i);
    return -1;
}

bool operator==(const DocumentState& a, const DocumentState& b) {
    return a.clips == b.clips && a.current == b.current && a.in_place == b.in_place && a.synthesis == b.synthesis;
}

std::string normalized_path(const std::string& path) {
    if (path.empty()) return path;
    std::error_code ec;
    const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
    return lexically_normal_path(ec ? std::filesystem::path(path) : absolute);
}

std::string lexically_normal_path(const std::filesystem::path& path) {
    std::string text = path.lexically_normal().string();
    const size_t first_other = text.find_first_not_of('/');
    const size_t slashes = first_other == std::string::npos ? text.size() : first_other;
    if (slashes > 1) text.erase(0, slashes - 1);
    return text;
}

}  // namespace motex::app
