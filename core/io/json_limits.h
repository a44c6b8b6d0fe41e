#pragma once
// A guard run on untrusted JSON text before any JSON library sees it: nlohmann's dump() and
// tinygltf's conversion of "extras"/"extensions" recurse once per nesting level, so a file
// of a million '[' would overflow the call stack.
#include <cstddef>
#include <optional>
#include <string_view>

namespace motex {

// Deepest nesting of objects and arrays any real glTF or project file needs is below 20.
constexpr int kMaxJsonDepth = 128;

// The byte offset of the first '[' or '{' that opens level `max_depth` + 1 (brackets inside
// strings do not count), or nullopt when `text` nests no deeper than `max_depth`. Linear
// time, no allocation; does not check that the text is valid JSON.
std::optional<size_t> json_too_deep_at(std::string_view text, int max_depth = kMaxJsonDepth);

}  // namespace motex
