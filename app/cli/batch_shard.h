#pragma once
// `batch --shard K/N`: the clips that machine K of N takes. A clip's shard is a function of its
// output name alone (FNV-1a 64 of "<name>" from OUT/<name>.<format>, mixed by SplitMix64's
// finalizer, modulo N), not of its place in the list: shards that list a growing library at
// different times, or get their inputs in another glob order or under another mount point,
// still agree on every clip they both see, so none is done twice or missed, and clips added
// later spread over the shards without moving the ones already there.
#include <string>
#include <string_view>

#include "core/error.h"

namespace motex::cli {

struct Shard {
    int index = 1;  // K, 1-based
    int count = 1;  // N; 1 is the whole batch
};

// "K/N" with 1 <= K <= N, digits only; the error quotes the text given.
Result<Shard> parse_shard(std::string_view text);

// 1..count: the shard that writes the output named `name`; the same on every machine.
int shard_of(std::string_view name, int count);

}  // namespace motex::cli
