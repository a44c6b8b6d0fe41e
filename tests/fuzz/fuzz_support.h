#pragma once
// Shared by the libFuzzer targets: each target feeds the input to one parser and checks the
// parser's contract on what it accepts. A broken contract aborts, so libFuzzer keeps the
// input as a finding, like a sanitizer report.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace motex::fuzz {

inline std::string_view as_text(const uint8_t* data, size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

// Reports a broken contract and aborts (libFuzzer writes the input to crash-<sha1>).
[[noreturn]] inline void contract_broken(const char* what) {
    std::fprintf(stderr, "fuzz: contract broken: %s\n", what);
    std::abort();
}

inline void expect(bool condition, const char* what) {
    if (!condition) contract_broken(what);
}

}  // namespace motex::fuzz
