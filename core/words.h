#pragma once
// How errors and help lines spell a list of accepted words.
#include <string>
#include <string_view>
#include <vector>

namespace motex {

// "a, b or c" ("a" for one word, "" for none).
inline std::string or_list(const std::vector<std::string_view>& words) {
    std::string text;
    for (std::size_t i = 0; i < words.size(); ++i)
        text += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + std::string(words[i]);
    return text;
}

}  // namespace motex
