#include "core/io/text_scanner.h"

#include <fast_float/fast_float.h>

#include <cmath>
#include <fstream>
#include <system_error>

namespace motex {

namespace {
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }
}  // namespace

void TextScanner::consume_break() {
    if (m_text[m_pos] == '\r' && m_pos + 1 < m_text.size() && m_text[m_pos + 1] == '\n') ++m_pos;
    ++m_pos;
    ++m_line;
    m_line_start = m_pos;
}

void TextScanner::skip_blanks() {
    while (m_pos < m_text.size() && is_blank(m_text[m_pos])) ++m_pos;
}

void TextScanner::skip_whitespace() {
    for (;;) {
        skip_blanks();
        if (!at_break()) return;
        consume_break();
    }
}

bool TextScanner::at_end() {
    skip_whitespace();
    return m_pos >= m_text.size();
}

bool TextScanner::at_line_end() {
    skip_blanks();
    return m_pos >= m_text.size() || at_break();
}

void TextScanner::skip_line() {
    while (m_pos < m_text.size() && !at_break()) ++m_pos;
    if (m_pos < m_text.size()) consume_break();
}

std::string_view TextScanner::next_token_on_line(TextLocation* where) {
    skip_blanks();
    if (where) *where = location();
    const size_t start = m_pos;
    while (m_pos < m_text.size() && !is_blank(m_text[m_pos]) && !at_break()) ++m_pos;
    return m_text.substr(start, m_pos - start);
}

std::string_view TextScanner::next_token(TextLocation* where) {
    skip_whitespace();
    return next_token_on_line(where);
}

std::string_view TextScanner::peek_token() {
    skip_whitespace();
    size_t end = m_pos;
    while (end < m_text.size() && !is_blank(m_text[end]) && m_text[end] != '\n' && m_text[end] != '\r') ++end;
    return m_text.substr(m_pos, end - m_pos);
}

std::string_view TextScanner::rest_of_line() {
    skip_blanks();
    const size_t start = m_pos;
    while (m_pos < m_text.size() && !at_break()) ++m_pos;
    size_t end = m_pos;
    while (end > start && is_blank(m_text[end - 1])) --end;
    if (m_pos < m_text.size()) consume_break();
    return m_text.substr(start, end - start);
}

bool parse_double(std::string_view token, double& out) {
    if (token.empty()) return false;
    const char* first = token.data();
    const char* last = token.data() + token.size();
    if (*first == '+') ++first;  // fast_float rejects a leading '+', real files have none but be kind
    // One sign only: "+-0" is not a number (fast_float would read the "-0" left after the '+').
    if (first == last || (first != token.data() && (*first == '-' || *first == '+'))) return false;
    double value = 0.0;
    const auto result = fast_float::from_chars(first, last, value);
    if (result.ec != std::errc() || result.ptr != last || !std::isfinite(value)) return false;
    out = value;
    return true;
}

bool parse_int(std::string_view token, long long& out) {
    if (token.empty() || token.size() > 18) return false;
    long long value = 0;
    size_t i = 0;
    const bool negative = token[0] == '-';
    if (token[0] == '-' || token[0] == '+') ++i;
    if (i == token.size()) return false;
    for (; i < token.size(); ++i) {
        if (token[i] < '0' || token[i] > '9') return false;
        value = value * 10 + (token[i] - '0');
    }
    out = negative ? -value : value;
    return true;
}

bool could_start_a_number(std::string_view token) {
    size_t i = 0;
    const auto sign = [&] {
        if (i < token.size() && (token[i] == '-' || token[i] == '+')) ++i;
    };
    const auto digits = [&] {
        while (i < token.size() && token[i] >= '0' && token[i] <= '9') ++i;
    };
    sign();
    digits();
    if (i < token.size() && token[i] == '.') ++i;
    digits();
    if (i < token.size() && (token[i] == 'e' || token[i] == 'E')) {
        ++i;
        sign();
        digits();
    }
    return i == token.size();
}

std::string format_warning(const std::string& file, const std::string& message, int line, int column) {
    std::string out = file.empty() ? std::string("<input>") : file;
    if (line > 0) {
        out += ':' + std::to_string(line);
        if (column > 0) out += ':' + std::to_string(column);
    }
    return out + ": warning: " + message;
}

std::string quote_token(std::string_view token) {
    std::string out = "'";
    const size_t limit = 40;
    for (size_t i = 0; i < token.size() && i < limit; ++i) {
        const unsigned char c = static_cast<unsigned char>(token[i]);
        if (c < 0x20 || c >= 0x7f) {
            static const char* hex = "0123456789abcdef";
            out += "\\x";
            out += hex[c >> 4];
            out += hex[c & 15];
        } else {
            out += static_cast<char>(c);
        }
    }
    if (token.size() > limit) out += "...";
    out += "'";
    return out;
}

Status read_text_file(const std::string& path, std::string& out, size_t max_bytes) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return make_error(path, "cannot open file for reading");
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if (size < 0) return make_error(path, "cannot read file size");
    if (static_cast<unsigned long long>(size) > max_bytes)
        return make_error(path, "file is too large (" + std::to_string(size) + " bytes)");
    in.seekg(0, std::ios::beg);
    out.assign(static_cast<size_t>(size), '\0');
    if (size > 0 && !in.read(out.data(), size)) return make_error(path, "cannot read file");
    return Ok{};
}

TextLocation location_of(std::string_view text, size_t offset) {
    TextLocation where;
    for (size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++where.line;
            where.column = 1;
        } else {
            ++where.column;
        }
    }
    return where;
}

}  // namespace motex
