#include "core/synth/settings.h"

#include <charconv>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>
#include <type_traits>

#include "core/io/text_scanner.h"
#include "core/words.h"

namespace motex {

namespace {

constexpr const char* kMethodNames[] = {"pixel", "patch", "tile", "pca", "joint", "multiscale"};
constexpr const char* kWeightingNames[] = {"physical", "correlation"};

// More channels than any skeleton has: a top_k or radius past the channel count keeps them all.
constexpr int kMaxChannelReach = 10000;
constexpr double kMaxEpsilon = 100.0;
constexpr double kMaxSigma = 10.0;  // PCA coefficients, in standard deviations
constexpr int kMaxListEntries = 4096;

constexpr MethodSet kPixelJoint = method_bit(Method::Pixel) | method_bit(Method::Joint);
constexpr MethodSet kJoins = method_bit(Method::Patch) | method_bit(Method::Tile) | method_bit(Method::Pca);
constexpr MethodSet kMultiscale = method_bit(Method::Multiscale);

template <std::size_t N>
std::vector<std::string_view> names(const char* const (&list)[N]) {
    return {std::begin(list), std::end(list)};
}

std::vector<Parameter> make_table() {
    using S = SynthesisSettings;
    return {
        {.name = "method", .field = &S::method, .choices = names(kMethodNames), .help = "synthesis method"},
        {.name = "frames",
         .field = &S::frames,
         .min = 1,
         .max = kMaxSynthesisFrames,
         .unit = "frames",
         .help = "output length"},
        {.name = "seed", .field = &S::seed, .help = "random seed: same seed and parameters, same output"},
        {.name = "neighborhood",
         .field = &S::neighborhood,
         .min = 1,
         .max = kMaxNeighborhood,
         .unit = "frames",
         .help = "previous frames compared, Gaussian-weighted",
         .methods = kPixelJoint},
        {.name = "weighting",
         .field = &S::weighting,
         .choices = names(kWeightingNames),
         .help = "how the channels weigh each other",
         .methods = kPixelJoint},
        {.name = "top_k",
         .field = &S::top_k,
         .min = 0,
         .max = kMaxChannelReach,
         .unit = "channels",
         .help = "correlation weighting: only the k most correlated channels (0 = all)",
         .methods = kPixelJoint},
        {.name = "physical_radius",
         .field = &S::physical_radius,
         .min = 0,
         .max = kMaxChannelReach,
         .unit = "columns",
         .help = "physical weighting: channels within this many columns",
         .methods = kPixelJoint},
        {.name = "epsilon",
         .field = &S::epsilon,
         .min = 0,
         .max = kMaxEpsilon,
         .help = "draw among the matches within (1 + epsilon) of the best",
         .methods = kPixelJoint | method_bit(Method::Patch)},
        {.name = "brute_force",
         .aliases = {"reference"},
         .field = &S::brute_force,
         .help = "brute-force scan (same output, slow; checks the fast path)",
         .methods = method_bit(Method::Pixel)},
        {.name = "transition",
         .field = &S::transition,
         .min = 0,
         .max = kMaxTransitionSeconds,
         .unit = "s",
         .help = "a unit switching source carries the jump as an offset decaying over this long",
         .methods = kPixelJoint},
        {.name = "overlap",
         .field = &S::overlap,
         .min = 1,
         .max = kMaxOverlapFrames,
         .unit = "frames",
         .help = "overlap searched and cut by the seam",
         .methods = kJoins},
        {.name = "min_jump",
         .field = &S::min_jump,
         .min = 0,
         .max = kMaxSynthesisFrames,
         .unit = "frames",
         .help = "a patch may not continue within this many frames of where the last came from",
         .methods = method_bit(Method::Patch)},
        {.name = "patch_frames",
         .field = &S::patch_frames,
         .min = 1,
         .max = kMaxSynthesisFrames,
         .unit = "frames",
         .help = "length of each patch copied",
         .methods = method_bit(Method::Patch)},
        {.name = "blend",
         .field = &S::blend,
         .min = 0,
         .max = kMaxOverlapFrames,
         .unit = "frames",
         .help = "blended around each joint's cut",
         .methods = kJoins},
        {.name = "stride_order",
         .aliases = {"strides"},
         .field = &S::stride_order,
         .min = 0,
         .max = kMaxSynthesisFrames,
         .max_entries = kMaxListEntries,
         .help = "indices of the strides to place, e.g. 0,2,1 (none: random, no immediate repeats)",
         .methods = method_bit(Method::Tile)},
        {.name = "pca_coefficients",
         .aliases = {"pca", "pca_coeffs"},
         .field = &S::pca_coefficients,
         .min = -kMaxSigma,
         .max = kMaxSigma,
         .max_entries = kMaxListEntries,
         .unit = "sigma",
         .help = "one coefficient per component, e.g. 1,-0.5 (none: drawn per stride)",
         .methods = method_bit(Method::Pca)},
        {.name = "patch_seconds",
         .field = &S::patch_seconds,
         .min = kMinPatchSeconds,
         .max = kMaxPatchSeconds,
         .unit = "s",
         .help = "patch length at every level of the pyramid (0.37 s: 11 frames at 30 fps)",
         .methods = kMultiscale},
        {.name = "coarse_patches",
         .field = &S::coarse_patches,
         .min = 1,
         .max = kMaxCoarsePatches,
         .unit = "patches",
         .help = "length of the coarsest level of the longest clip (sets the number of levels)",
         .methods = kMultiscale},
        {.name = "rounds",
         .field = &S::rounds,
         .min = 1,
         .max = kMaxRounds,
         .help = "match-and-vote rounds per level",
         .methods = kMultiscale},
        {.name = "alpha",
         .field = &S::alpha,
         .min = kMinAlpha,
         .max = kMaxAlpha,
         .help = "completeness: small values make the output use every part of the input",
         .methods = kMultiscale},
        {.name = "cleanup", .field = &S::cleanup, .help = "lock planted feet with leg IK afterwards"},
    };
}

// Whole numbers in full ("200000", where the shortest form would be "2e+05"), others shortest.
std::string number_text(double value) {
    if (std::abs(value) < 1e15 && value == std::trunc(value)) return std::to_string(static_cast<long long>(value));
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

std::string with_unit(const std::string& text, const Parameter& p) {
    return p.unit.empty() ? text : text + " " + std::string(p.unit);
}

std::string choices_text(const Parameter& p) { return or_list(p.choices); }

// "expected frames between 1 and 200000": what set_parameter and validate say before ", got ...".
std::string expectation(const Parameter& p) {
    const std::string name(p.name);
    const std::string bounds = " between " + number_text(p.min) + " and " + number_text(p.max);
    switch (p.type()) {
        case ParameterType::Int:
        case ParameterType::Double:
            return "expected " + name + bounds;
        case ParameterType::Uint64:
            return "expected " + name + " between 0 and " + std::to_string(std::numeric_limits<std::uint64_t>::max());
        case ParameterType::Bool:
            return "expected " + name + " on or off";
        case ParameterType::Choice:
            return "expected " + name + " " + choices_text(p);
        case ParameterType::IntList:
        case ParameterType::DoubleList:
            return "expected " + name + " as comma-separated " +
                   (p.type() == ParameterType::IntList ? "whole numbers" : "numbers") + bounds + ", at most " +
                   std::to_string(p.max_entries) + ", or none";
    }
    return "expected " + name;
}

// ---- one value: parse, check, print -------------------------------------------------------

template <class T>
std::optional<T> parse_value(const Parameter& p, std::string_view text);

template <>
std::optional<int> parse_value<int>(const Parameter&, std::string_view text) {
    long long value = 0;
    if (!parse_int(text, value) || value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max())
        return std::nullopt;
    return static_cast<int>(value);
}

template <>
std::optional<std::uint64_t> parse_value<std::uint64_t>(const Parameter&, std::string_view text) {
    std::uint64_t value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
}

template <>
std::optional<double> parse_value<double>(const Parameter&, std::string_view text) {
    double value = 0.0;
    if (!parse_double(text, value)) return std::nullopt;
    return value;
}

template <>
std::optional<bool> parse_value<bool>(const Parameter&, std::string_view text) {
    if (text == "on" || text == "true" || text == "1") return true;
    if (text == "off" || text == "false" || text == "0") return false;
    return std::nullopt;
}

template <class Enum>
std::optional<Enum> parse_choice(const Parameter& p, std::string_view text) {
    for (std::size_t i = 0; i < p.choices.size(); ++i)
        if (text == p.choices[i]) return static_cast<Enum>(i);
    return std::nullopt;
}

template <>
std::optional<Method> parse_value<Method>(const Parameter& p, std::string_view text) {
    return parse_choice<Method>(p, text);
}

template <>
std::optional<Weighting> parse_value<Weighting>(const Parameter& p, std::string_view text) {
    return parse_choice<Weighting>(p, text);
}

// Comma-separated entries; "" and "none" are the empty list. Stops past max_entries, so a
// huge text cannot allocate a huge list.
template <class T>
std::optional<std::vector<T>> parse_list(const Parameter& p, std::string_view text) {
    std::vector<T> out;
    if (text.empty() || text == "none") return out;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        if (static_cast<int>(out.size()) >= p.max_entries) return std::nullopt;
        const std::optional<T> entry = parse_value<T>(p, text.substr(start, comma - start));
        if (!entry) return std::nullopt;
        out.push_back(*entry);
        start = comma + 1;
    }
    return out;
}

template <>
std::optional<std::vector<int>> parse_value<std::vector<int>>(const Parameter& p, std::string_view text) {
    return parse_list<int>(p, text);
}

template <>
std::optional<std::vector<double>> parse_value<std::vector<double>>(const Parameter& p, std::string_view text) {
    return parse_list<double>(p, text);
}

template <class T>
bool in_range(const Parameter& p, const T& value) {
    if constexpr (std::is_same_v<T, int> || std::is_same_v<T, double>)
        return value >= p.min && value <= p.max;  // false for NaN
    else if constexpr (std::is_enum_v<T>)
        return static_cast<std::size_t>(value) < p.choices.size();
    else
        return true;  // bool, and uint64 over its whole range
}

template <class T>
std::string value_text(const Parameter& p, const T& value) {
    if constexpr (std::is_same_v<T, bool>)
        return value ? "on" : "off";
    else if constexpr (std::is_enum_v<T>)
        return in_range(p, value) ? std::string(p.choices[static_cast<std::size_t>(value)])
                                  : std::to_string(static_cast<int>(value));
    else if constexpr (std::is_same_v<T, double>)
        return number_text(value);
    else
        return std::to_string(value);
}

template <class T>
std::string value_text(const Parameter& p, const std::vector<T>& values) {
    std::string text;
    for (const T& v : values) text += (text.empty() ? "" : ",") + value_text(p, v);
    return text.empty() ? "none" : text;
}

template <class T>
Status check_value(const Parameter& p, const T& value) {
    if (in_range(p, value)) return Ok{};
    return engine_error(expectation(p) + ", got " + value_text(p, value));
}

template <class T>
Status check_value(const Parameter& p, const std::vector<T>& values) {
    const std::string name(p.name);
    if (static_cast<int>(values.size()) > p.max_entries)
        return engine_error("expected at most " + std::to_string(p.max_entries) + " entries in " + name + ", got " +
                            std::to_string(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i)
        if (!in_range(p, values[i]))
            return engine_error("expected " + name + "[" + std::to_string(i) + "] between " + number_text(p.min) +
                                " and " + number_text(p.max) + ", got " + value_text(p, values[i]));
    return Ok{};
}

template <class T>
Status set_from_text(SynthesisSettings& settings, const Parameter& p, T SynthesisSettings::*field,
                     std::string_view text) {
    const std::optional<T> value = parse_value<T>(p, text);
    if (!value || !check_value(p, *value)) return engine_error(expectation(p) + ", got " + quote_token(text));
    settings.*field = *value;
    return Ok{};
}

std::string unknown_parameter(std::string_view name) {
    std::string known;
    for (const Parameter& p : synthesis_parameters()) known += (known.empty() ? "" : ", ") + std::string(p.name);
    return "expected a synthesis parameter (" + known + "), got " + quote_token(name);
}

std::string methods_prefix(const Parameter& p) {
    if (p.methods == kAllMethods) return "";
    std::string prefix;
    for (int m = 0; m < static_cast<int>(std::size(kMethodNames)); ++m)
        if (applies_to(p, static_cast<Method>(m))) prefix += (prefix.empty() ? "" : "/") + std::string(kMethodNames[m]);
    return prefix + ": ";
}

}  // namespace

const char* method_name(Method m) { return kMethodNames[static_cast<int>(m)]; }

bool parse_method(const std::string& name, Method& out) {
    for (int i = 0; i < static_cast<int>(std::size(kMethodNames)); ++i)
        if (name == kMethodNames[i]) {
            out = static_cast<Method>(i);
            return true;
        }
    return false;
}

const char* weighting_name(Weighting w) { return kWeightingNames[static_cast<int>(w)]; }

bool parse_weighting(const std::string& name, Weighting& out) {
    for (int i = 0; i < static_cast<int>(std::size(kWeightingNames)); ++i)
        if (name == kWeightingNames[i]) {
            out = static_cast<Weighting>(i);
            return true;
        }
    return false;
}

ParameterType Parameter::type() const {
    constexpr ParameterType kByField[] = {ParameterType::Int,     ParameterType::Uint64,    ParameterType::Double,
                                          ParameterType::Bool,    ParameterType::Choice,    ParameterType::Choice,
                                          ParameterType::IntList, ParameterType::DoubleList};
    static_assert(std::size(kByField) == std::variant_size_v<ParameterField>);
    return kByField[field.index()];
}

const std::vector<Parameter>& synthesis_parameters() {
    static const std::vector<Parameter> table = make_table();
    return table;
}

const Parameter* find_parameter(std::string_view name) {
    for (const Parameter& p : synthesis_parameters()) {
        if (p.name == name) return &p;
        for (const std::string_view alias : p.aliases)
            if (alias == name) return &p;
    }
    return nullptr;
}

bool applies_to(const Parameter& parameter, Method method) { return (parameter.methods & method_bit(method)) != 0; }

Status validate(const SynthesisSettings& settings) {
    for (const Parameter& p : synthesis_parameters()) {
        const Status checked = std::visit([&](auto field) { return check_value(p, settings.*field); }, p.field);
        if (!checked) return checked;
    }
    return Ok{};
}

Status set_parameter(SynthesisSettings& settings, std::string_view name, std::string_view text) {
    const Parameter* p = find_parameter(name);
    if (p == nullptr) return engine_error(unknown_parameter(name));
    return std::visit([&](auto field) { return set_from_text(settings, *p, field, text); }, p->field);
}

std::string parameter_text(const SynthesisSettings& settings, const Parameter& parameter) {
    return std::visit([&](auto field) { return value_text(parameter, settings.*field); }, parameter.field);
}

std::string default_text(const Parameter& parameter) { return parameter_text(SynthesisSettings{}, parameter); }

std::string range_text(const Parameter& p) {
    const std::string bounds = number_text(p.min) + ".." + number_text(p.max);
    switch (p.type()) {
        case ParameterType::Int:
        case ParameterType::Double:
            return with_unit(bounds, p);
        case ParameterType::Uint64:
            return "0.." + std::to_string(std::numeric_limits<std::uint64_t>::max());
        case ParameterType::Bool:
            return "on or off";
        case ParameterType::Choice:
            return choices_text(p);
        case ParameterType::IntList:
        case ParameterType::DoubleList:
            return "comma-separated, each " + with_unit(bounds, p) + ", at most " + std::to_string(p.max_entries) +
                   ", or none";
    }
    return bounds;
}

std::string help_text(const Parameter& p) {
    // A flag needs no value; it only turns the parameter on.
    const std::string range = p.type() == ParameterType::Bool ? "" : range_text(p) + "; ";
    return methods_prefix(p) + std::string(p.help) + " [" + range + "default " + default_text(p) + "]";
}

}  // namespace motex
