#pragma once
// What the ASF reader (asf_read.cpp) and the AMC reader (amc_read.cpp) share; private to core/io.
#include <string>
#include <string_view>

#include "core/error.h"
#include "core/io/text_scanner.h"

namespace motex::asf_amc {

inline std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return out;
}

// Control bytes other than blanks and line breaks mean the file is not text (or is
// truncated garbage); saying so beats a confusing "expected ..." further on.
inline Status reject_binary(std::string_view text, const std::string& file) {
    int line = 1;
    size_t line_start = 0;
    for (size_t i = 0; i < text.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c == '\n' || (c == '\r' && (i + 1 >= text.size() || text[i + 1] != '\n'))) {
            ++line;
            line_start = i + 1;
            continue;
        }
        if (c < 0x20 && c != '\t' && c != '\r' && c != '\v' && c != '\f')
            return make_error(
                file, "expected text, found the control byte " + quote_token(text.substr(i, 1)) + " (binary file?)",
                line, int(i - line_start) + 1);
    }
    return Ok{};
}

inline bool is_blank_text(std::string_view text) {
    for (char c : text)
        if (c != ' ' && c != '\t' && c != '\r' && c != '\n' && c != '\v' && c != '\f') return false;
    return true;
}

}  // namespace motex::asf_amc
