#pragma once
// The one random draw of motex. std::mt19937_64's sequence is fixed by the C++ standard, but
// the standard library's distributions are not (libstdc++ and libc++ give different numbers),
// so every draw goes through these functions: one seed, the same walk on any machine.
#include <cstddef>
#include <cstdint>
#include <random>

namespace motex {

class Random {
public:
    explicit Random(std::uint64_t seed) : m_engine(seed) {}

    // Uniform in [0, 1), from 53 random bits.
    double unit() { return static_cast<double>(m_engine() >> 11) * 0x1.0p-53; }
    // Uniform index in [0, count); count must be > 0.
    std::size_t index(std::size_t count) {
        const auto i = static_cast<std::size_t>(unit() * static_cast<double>(count));
        return i < count ? i : count - 1;
    }
    // Uniform integer in [low, high]; low <= high.
    long long integer(long long low, long long high) {
        return low + static_cast<long long>(index(static_cast<std::size_t>(high - low) + 1));
    }
    // Standard normal (Marsaglia's polar method: two uniforms per pair, no library code).
    double normal();

private:
    std::mt19937_64 m_engine;
    double m_spare = 0.0;
    bool m_has_spare = false;
};

}  // namespace motex
