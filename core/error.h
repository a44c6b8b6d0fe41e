#pragma once
// Errors at the input boundary are values (STYLE.md rule 6): a parser returns
// Result<T>, which holds either the value or an Error naming file, line and column.
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace motex {

struct Error {
    std::string file;     // path as the user gave it; may be empty for in-memory input
    int line = 0;         // 1-based; 0 when no line applies
    int column = 0;       // 1-based; 0 when no column applies
    std::string message;  // starts with "expected ..." where a token was wrong

    // "file:line:col: error: message", or "file: error: message" without a line.
    std::string to_string() const;
};

inline Error make_error(std::string file, std::string message, int line = 0, int column = 0) {
    return Error{std::move(file), line, column, std::move(message)};
}

// An error of the engine rather than of an input file: no file, line or column.
inline Error engine_error(std::string message) { return Error{"", 0, 0, std::move(message)}; }

template <class T>
class [[nodiscard]] Result {
public:
    Result(T value) : m_state(std::move(value)) {}
    Result(Error error) : m_state(std::move(error)) {}

    bool ok() const { return std::holds_alternative<T>(m_state); }
    explicit operator bool() const { return ok(); }

    T& value() & { return std::get<T>(m_state); }
    const T& value() const& { return std::get<T>(m_state); }
    T&& value() && { return std::get<T>(std::move(m_state)); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }

    const Error& error() const { return std::get<Error>(m_state); }

private:
    std::variant<T, Error> m_state;
};

// For operations that produce nothing but may fail (file writes).
struct Ok {};
using Status = Result<Ok>;

}  // namespace motex
