#pragma once
// A cursor over a text file that knows its line and column, for the BVH, ASF and AMC
// readers. Any of CR, LF and CRLF ends a line; spaces and tabs separate tokens.
#include <string>
#include <string_view>

#include "core/error.h"

namespace motex {

struct TextLocation {
    int line = 1;
    int column = 1;
};

// Line and column (1-based) of byte `offset` of `text`, e.g. for a JSON parser's error offset.
// LF ends a line.
TextLocation location_of(std::string_view text, size_t offset);

class TextScanner {
public:
    TextScanner(std::string_view text, std::string file) : m_text(text), m_file(std::move(file)) {}

    const std::string& file() const { return m_file; }
    TextLocation location() const { return {m_line, int(m_pos - m_line_start) + 1}; }
    size_t offset() const { return m_pos; }
    size_t size() const { return m_text.size(); }
    size_t remaining() const { return m_text.size() - m_pos; }

    // Skips spaces and tabs (not line breaks).
    void skip_blanks();
    // Skips spaces, tabs and line breaks.
    void skip_whitespace();
    // True after skip_whitespace() when nothing is left.
    bool at_end();
    // True when only blanks stand before the next line break or the end.
    bool at_line_end();
    // Moves past the next line break (or to the end).
    void skip_line();

    // The next token, skipping whitespace including line breaks; empty at the end.
    // `where` receives the token's location.
    std::string_view next_token(TextLocation* where = nullptr);
    // The next token on this line only; empty if the line has no more tokens.
    std::string_view next_token_on_line(TextLocation* where = nullptr);
    std::string_view peek_token();
    // The rest of the current line without leading/trailing blanks; moves past its break.
    std::string_view rest_of_line();

    // Error at the current position or at a given location.
    Error error(std::string message) const { return error_at(location(), std::move(message)); }
    Error error_at(TextLocation where, std::string message) const {
        return make_error(m_file, std::move(message), where.line, where.column);
    }

private:
    bool at_break() const { return m_pos < m_text.size() && (m_text[m_pos] == '\n' || m_text[m_pos] == '\r'); }
    void consume_break();

    std::string_view m_text;
    std::string m_file;
    size_t m_pos = 0;
    size_t m_line_start = 0;
    int m_line = 1;
};

// Whole-token number parsing (fast_float): true only when every character is used and
// the value is finite. Accepts ".0083333", "5.1e-06", "-0", "+1".
bool parse_double(std::string_view token, double& out);
bool parse_int(std::string_view token, long long& out);

// True when `token` could be the start of a number cut short by the end of a file
// ("-", "1.5e-"): a sign, digits, a '.', digits, an exponent, each part optional.
bool could_start_a_number(std::string_view token);

// "file:line:col: warning: message" (line and column left out when 0), the form every
// entry of Motion::warnings takes.
std::string format_warning(const std::string& file, const std::string& message, int line = 0, int column = 0);

// Shows a token in an error message: quoted, control bytes escaped, long ones cut.
std::string quote_token(std::string_view token);

// Reads a whole file into `out`; the error names the file. Refuses files above
// `max_bytes` so a wrong path to a huge file cannot exhaust memory.
Status read_text_file(const std::string& path, std::string& out, size_t max_bytes = size_t(1) << 31);

}  // namespace motex
