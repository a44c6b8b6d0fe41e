#include "app/cli/batch_shard.h"

#include <cstdint>

namespace motex::cli {

namespace {

// A positive decimal number of at most 9 digits (so it fits an int), or -1.
int parse_count(std::string_view digits) {
    if (digits.empty() || digits.size() > 9) return -1;
    int value = 0;
    for (char c : digits) {
        if (c < '0' || c > '9') return -1;
        value = value * 10 + (c - '0');
    }
    return value;
}

std::uint64_t fnv1a_64(std::string_view bytes) {
    std::uint64_t hash = 0xcbf29ce484222325ULL;
    for (char c : bytes) {
        hash ^= static_cast<unsigned char>(c);
        hash *= 0x100000001b3ULL;
    }
    return hash;
}

// FNV-1a's low bits depend only on the low bits of each byte (the multiplier is odd), so a
// small N would see few of the name's bits; SplitMix64's finalizer spreads all of them.
std::uint64_t mix(std::uint64_t x) {
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

}  // namespace

Result<Shard> parse_shard(std::string_view text) {
    const std::size_t slash = text.find('/');
    Shard shard;
    if (slash != std::string_view::npos) {
        shard.index = parse_count(text.substr(0, slash));
        shard.count = parse_count(text.substr(slash + 1));
    }
    if (slash == std::string_view::npos || shard.index < 1 || shard.count < shard.index)
        return engine_error("--shard: expected K/N with 1 <= K <= N, got '" + std::string(text) + "'");
    return shard;
}

int shard_of(std::string_view name, int count) {
    return 1 + static_cast<int>(mix(fnv1a_64(name)) % static_cast<std::uint64_t>(count));
}

}  // namespace motex::cli
