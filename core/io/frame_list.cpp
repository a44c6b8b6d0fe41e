#include "core/io/frame_list.h"

#include "core/io/text_scanner.h"

namespace motex {

namespace {

constexpr size_t kMaxFrames = 1'000'000;  // a list longer than this is a typo, not a request

Error item_error(std::string_view item, size_t column, std::string message) {
    return make_error("--frames", message + " in " + quote_token(item), 1, static_cast<int>(column) + 1);
}

bool parse_index(std::string_view token, long long& out) { return parse_int(token, out) && out >= 0; }

Status append_item(std::string_view item, size_t column, int frame_count, std::vector<int>& out) {
    std::string_view range = item;
    long long step = 1;
    if (const size_t colon = item.find(':'); colon != std::string_view::npos) {
        range = item.substr(0, colon);
        if (!parse_int(item.substr(colon + 1), step) || step <= 0)
            return item_error(item, column, "expected a positive step after ':'");
    }
    long long first = 0, last = 0;
    if (const size_t dash = range.find('-', 1); dash != std::string_view::npos) {
        if (!parse_index(range.substr(0, dash), first) || !parse_index(range.substr(dash + 1), last))
            return item_error(item, column, "expected a range FIRST-LAST of frame numbers");
        if (last < first) return item_error(item, column, "expected a range whose end is not before its start");
    } else {
        if (!parse_index(range, first)) return item_error(item, column, "expected a frame number");
        last = first;
    }
    if (last >= frame_count)
        return item_error(item, column,
                          "expected frames below " + std::to_string(frame_count) + " (the clip's frame count)");
    for (long long f = first; f <= last; f += step) {
        if (out.size() >= kMaxFrames) return item_error(item, column, "expected at most 1000000 frames");
        out.push_back(static_cast<int>(f));
    }
    return Ok{};
}

}  // namespace

Result<std::vector<int>> parse_frame_list(std::string_view text, int frame_count) {
    std::vector<int> out;
    if (text.empty()) return make_error("--frames", "expected a list of frames such as 0,10,20");
    size_t start = 0;
    while (start <= text.size()) {
        size_t end = text.find(',', start);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view item = text.substr(start, end - start);
        if (item.empty()) return item_error(item, start, "expected a frame number between commas");
        if (Status s = append_item(item, start, frame_count, out); !s) return s.error();
        start = end + 1;
    }
    return out;
}

}  // namespace motex
