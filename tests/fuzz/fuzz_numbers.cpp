// libFuzzer target: the number and list parsers behind the command line and `set PARAM
// VALUE`: parse_double and parse_int (checked against the standard library), frame lists
// (core/io/frame_list.h) and the synthesis parameter parser (core/synth/settings.h).
// The first input byte picks the frame count for frame lists; the rest is the text.
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

#include "core/io/frame_list.h"
#include "core/io/text_scanner.h"
#include "core/synth/settings.h"
#include "fuzz_support.h"

using namespace motex;

namespace {

void check_numbers(std::string_view text) {
    double d = 0.0;
    if (parse_double(text, d)) {
        fuzz::expect(std::isfinite(d), "parse_double accepted a non-finite value");
        const std::string copy(text);
        char* end = nullptr;
        const double reference = std::strtod(copy.c_str(), &end);
        fuzz::expect(end == copy.c_str() + copy.size(), "parse_double accepted what strtod does not read whole");
        fuzz::expect(reference == d, "parse_double and strtod disagree");
    }
    long long i = 0;
    if (parse_int(text, i)) {
        std::string_view digits = text;
        if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
        long long reference = 0;
        const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), reference);
        fuzz::expect(ec == std::errc() && end == digits.data() + digits.size(),
                     "parse_int accepted what from_chars rejects");
        fuzz::expect(reference == i, "parse_int and from_chars disagree");
    }
}

void check_frame_list(std::string_view text, int frame_count) {
    Result<std::vector<int>> frames = parse_frame_list(text, frame_count);
    if (!frames) {
        // An item's error points at it; only the empty list has no column to name.
        fuzz::expect(text.empty() || frames.error().column >= 1, "a frame list error without a column");
        return;
    }
    fuzz::expect(!frames->empty(), "parse_frame_list accepted an empty list");
    fuzz::expect(frames->size() <= 1'000'000, "parse_frame_list returned more than 1000000 frames");
    for (int f : *frames) fuzz::expect(f >= 0 && f < frame_count, "parse_frame_list returned a frame out of range");
}

void check_parameters(const std::string& text) {
    for (const Parameter& parameter : synthesis_parameters()) {
        SynthesisSettings settings;
        if (set_parameter(settings, parameter.name, text).ok())
            fuzz::expect(validate(settings).ok(), "set_parameter accepted an out-of-range value");
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0) return 0;
    // Frame counts from 1 to about 2^31 (a few common small ones, then powers of two).
    const int selector = data[0];
    const int frame_count =
        selector < 128 ? selector + 1 : int(std::min<long long>((1LL << ((selector - 128) % 32)) + 1, 0x7fffffff));
    const std::string_view text = fuzz::as_text(data + 1, size - 1);
    check_numbers(text);
    check_frame_list(text, frame_count);
    check_parameters(std::string(text));
    return 0;
}
