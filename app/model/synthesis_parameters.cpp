#include "app/model/synthesis_parameters.h"

#include <charconv>
#include <cmath>

#include "app/model/document_state.h"
#include "core/io/text_scanner.h"

namespace motex::app {

namespace {

struct IntRange {
    const char* name;
    int SynthesisSettings::*field;
    int min, max;
};

constexpr IntRange kIntParameters[] = {
    {"frames", &SynthesisSettings::frames, 1, 1000000},
    {"neighborhood", &SynthesisSettings::neighborhood, 1, 10000},
    {"top_k", &SynthesisSettings::top_k, 0, 100000},
    {"physical_radius", &SynthesisSettings::physical_radius, 0, 10000},
    {"overlap", &SynthesisSettings::overlap, 1, 10000},
    {"min_jump", &SynthesisSettings::min_jump, 0, 1000000},
    {"patch_frames", &SynthesisSettings::patch_frames, 1, 1000000},
    {"blend", &SynthesisSettings::blend, 0, 10000},
};

constexpr double kMaxEpsilon = 100.0;
constexpr double kMaxSigma = 10.0;        // PCA coefficients, in standard deviations
constexpr size_t kMaxListEntries = 4096;  // pca and stride_order entries

std::string range_text(const char* name, long long min, long long max) {
    return "expected " + std::string(name) + " between " + std::to_string(min) + " and " + std::to_string(max);
}

// Comma-separated numbers; "" and "none" give an empty list.
template <class T, class Parse>
bool parse_list(const std::string& text, std::vector<T>& out, Parse parse) {
    out.clear();
    if (text.empty() || text == "none") return true;
    size_t start = 0;
    while (start <= text.size()) {
        const size_t comma = std::min(text.find(',', start), text.size());
        if (out.size() >= kMaxListEntries) return false;
        T value{};
        if (!parse(std::string_view(text).substr(start, comma - start), value)) return false;
        out.push_back(value);
        start = comma + 1;
    }
    return true;
}

bool parse_sigma(std::string_view token, double& out) { return parse_double(token, out) && std::abs(out) <= kMaxSigma; }

bool parse_stride_index(std::string_view token, int& out) {
    long long value = 0;
    if (!parse_int(token, value) || value < 0 || value > 1000000) return false;
    out = int(value);
    return true;
}

bool parse_bool(const std::string& text, bool& out) {
    if (text == "on" || text == "true" || text == "1") out = true;
    else if (text == "off" || text == "false" || text == "0") out = false;
    else return false;
    return true;
}

}  // namespace

const std::vector<std::string>& synthesis_parameter_names() {
    static const std::vector<std::string> names = {"method",   "frames",  "seed",         "neighborhood", "weighting",
                                                   "top_k",    "physical_radius", "epsilon", "overlap",   "min_jump",
                                                   "patch_frames", "blend", "pca",         "stride_order", "cleanup"};
    return names;
}

std::string set_synthesis_parameter(SynthesisSettings& settings, const std::string& name, const std::string& value) {
    const std::string got = ", got " + quote_token(value);
    for (const IntRange& p : kIntParameters) {
        if (name != p.name) continue;
        long long v = 0;
        if (!parse_int(value, v) || v < p.min || v > p.max) return range_text(p.name, p.min, p.max) + got;
        settings.*p.field = int(v);
        return "";
    }
    if (name == "method") {
        if (!parse_method(value, settings.method)) return "expected method pixel, patch, tile, pca or joint" + got;
    } else if (name == "weighting") {
        if (!parse_weighting(value, settings.weighting)) return "expected weighting physical or correlation" + got;
    } else if (name == "seed") {
        std::uint64_t seed = 0;
        const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), seed);
        if (value.empty() || ec != std::errc() || end != value.data() + value.size())
            return "expected seed, a whole number 0 or more" + got;
        settings.seed = seed;
    } else if (name == "epsilon") {
        double e = 0.0;
        if (!parse_double(value, e) || e < 0.0 || e > kMaxEpsilon) return "expected epsilon between 0 and 100" + got;
        settings.epsilon = e;
    } else if (name == "cleanup") {
        if (!parse_bool(value, settings.cleanup)) return "expected cleanup on or off" + got;
    } else if (name == "pca") {
        std::vector<double> coefficients;
        if (!parse_list(value, coefficients, parse_sigma))
            return "expected pca as comma-separated coefficients between -10 and 10 (sigma), or none" + got;
        settings.pca_coefficients = std::move(coefficients);
    } else if (name == "stride_order") {
        std::vector<int> order;
        if (!parse_list(value, order, parse_stride_index))
            return "expected stride_order as comma-separated stride indices, or none" + got;
        settings.stride_order = std::move(order);
    } else {
        std::string known;
        for (const std::string& n : synthesis_parameter_names()) known += (known.empty() ? "" : ", ") + n;
        return "expected a synthesis parameter (" + known + "), got " + quote_token(name);
    }
    return "";
}

std::string check_synthesis_settings(const SynthesisSettings& settings) {
    for (const IntRange& p : kIntParameters) {
        const int v = settings.*p.field;
        if (v < p.min || v > p.max) return range_text(p.name, p.min, p.max) + ", got " + std::to_string(v);
    }
    if (!(settings.epsilon >= 0.0 && settings.epsilon <= kMaxEpsilon)) return "expected epsilon between 0 and 100";
    if (settings.pca_coefficients.size() > kMaxListEntries || settings.stride_order.size() > kMaxListEntries)
        return "expected at most 4096 pca coefficients and stride_order entries";
    for (const double c : settings.pca_coefficients)
        if (!(std::abs(c) <= kMaxSigma)) return "expected pca coefficients between -10 and 10 (sigma)";
    for (const int s : settings.stride_order)
        if (s < 0) return "expected stride_order indices 0 or more";
    return "";
}

}  // namespace motex::app
