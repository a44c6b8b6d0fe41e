#pragma once
// The synthesis settings: what a user chooses for one run, the same for every method
// (DESIGN.md "Methods"). The facade (core/synth/synthesis.h) maps them to each method's own
// parameters. Every parameter is one entry of the table below (name, type, range, default,
// unit, help, methods); the CLI's flags and help, the app's sliders and `set`, the project file
// and the JSON report (core/synth/settings_json.h) all come from it, so a new parameter is its
// field in SynthesisSettings plus one entry in synthesis_parameters() (settings.cpp).
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/error.h"

namespace motex {

// The largest output length, neighbourhood and overlap any method accepts (they bound what bad
// settings can allocate).
constexpr int kMaxSynthesisFrames = 200000;
constexpr int kMaxNeighborhood = 1000;
constexpr int kMaxOverlapFrames = 2048;
// The longest transition (seconds of a switch's offset decay) and the default one: off, because
// on real walks it helps joint on the CMU BVH and Bandai walks but swings joint's Euler angles on
// the ASF/AMC walks near gimbal lock, and raises pixel's mean jerk and skate (README, "Transitions").
constexpr double kMaxTransitionSeconds = 2.0;
constexpr double kDefaultTransitionSeconds = 0.0;
// multiscale's ranges: patch length in seconds, coarsest level in patches, rounds, alpha.
constexpr double kMinPatchSeconds = 0.125, kMaxPatchSeconds = 10.0;
constexpr int kMaxCoarsePatches = 100, kMaxRounds = 20;
constexpr double kMinAlpha = 0.001, kMaxAlpha = 1000.0;

enum class Method { Pixel, Patch, Tile, Pca, Joint, Multiscale };
enum class Weighting { Physical, Correlation };

const char* method_name(Method m);  // "pixel", ...
bool parse_method(const std::string& name, Method& out);
const char* weighting_name(Weighting w);  // "physical", "correlation"
bool parse_weighting(const std::string& name, Weighting& out);

struct SynthesisSettings {
    Method method = Method::Patch;
    int frames = 1200;  // output length
    std::uint64_t seed = 1;

    // pixel and joint (paper Sec. 3.1, 4)
    int neighborhood = 20;  // previous frames compared, Gaussian-weighted
    Weighting weighting = Weighting::Correlation;
    int top_k = 0;             // correlation weighting: only the k most correlated channels (0 = all)
    int physical_radius = 2;   // physical weighting: channels within this many columns
    double epsilon = 0.1;      // candidates within (1 + epsilon) of the best are drawn from
    bool brute_force = false;  // pixel: the brute-force scan (same output, for checking the fast path)
    double transition = kDefaultTransitionSeconds;  // seconds a switch's offset decays over (0 = off)

    // patch, tile, pca joins (paper Sec. 3.2, 3.3)
    int overlap = 20;        // frames of overlap searched and cut in
    int min_jump = 60;       // a piece may not continue within this many frames of where A came from
    int patch_frames = 120;  // length of each patch copied (patch method)
    int blend = 4;           // frames blended around each joint's cut

    // tile and pca (paper Sec. 3.3, 5)
    std::vector<int> stride_order;             // tile: indices of strides to place (empty: random)
    std::vector<double> pca_coefficients;      // pca: per component, in sigma (empty: random)
    std::vector<std::vector<int>> boundaries;  // manual stride boundaries per clip (empty: automatic)

    // multiscale (GenMM, Li et al. 2023): core/synth/multiscale.h
    double patch_seconds = 0.37;  // patch length at every level (11 frames at 30 fps)
    int coarse_patches = 5;       // coarsest level of the longest clip, in patches (sets the levels)
    int rounds = 3;               // match-and-vote rounds per level
    double alpha = 0.01;          // completeness: distances over (alpha + the input patch's best)

    bool cleanup = false;  // lock planted feet with leg IK afterwards

    bool operator==(const SynthesisSettings&) const = default;
};

// ---- the parameter table ----------------------------------------------------------------

// A parameter's field in SynthesisSettings; its type says how the value is spelled as text
// and JSON. `boundaries` is not in the table: it is each clip's stride marks, given per clip.
using ParameterField =
    std::variant<int SynthesisSettings::*, std::uint64_t SynthesisSettings::*, double SynthesisSettings::*,
                 bool SynthesisSettings::*, Method SynthesisSettings::*, Weighting SynthesisSettings::*,
                 std::vector<int> SynthesisSettings::*, std::vector<double> SynthesisSettings::*>;

enum class ParameterType { Int, Uint64, Double, Bool, Choice, IntList, DoubleList };

// The methods a parameter steers, as bits of Method.
using MethodSet = unsigned;
constexpr MethodSet method_bit(Method m) { return 1u << static_cast<unsigned>(m); }
constexpr MethodSet kAllMethods = 0x3fu;

struct Parameter {
    std::string_view name{};                  // snake_case: project file, report, `set`; CLI flag with '_' as '-'
    std::vector<std::string_view> aliases{};  // older spellings still read ("pca" of old project files)
    ParameterField field{};
    double min = 0.0, max = 0.0;              // Int, Double: the value; lists: each entry (Uint64: its whole range)
    std::vector<std::string_view> choices{};  // Choice: the names, in the enum's order
    int max_entries = 0;                      // lists: the most entries
    std::string_view unit{};                  // "frames", "sigma", or empty
    std::string_view help{};                  // one line, without range or default
    MethodSet methods = kAllMethods;          // the methods it applies to

    ParameterType type() const;
};

// Every parameter, in the order the CLI's help lists them.
const std::vector<Parameter>& synthesis_parameters();
// The parameter called `name` or one of its aliases; null when there is none.
const Parameter* find_parameter(std::string_view name);
bool applies_to(const Parameter& parameter, Method method);

// Ok when every parameter of `settings` is inside the table's range (no method refuses a value
// for its range then); else an error naming the first broken rule, as
// "expected neighborhood between 1 and 1000, got 0".
Status validate(const SynthesisSettings& settings);

// Sets parameter `name` (or an alias) from its text: "30", "tile", "0.5,-1" ("none" or "" for an
// empty list), "on"/"off" (also true/false, 1/0). On failure `settings` is unchanged and the
// error says what was expected: "expected overlap between 1 and 2048, got '0'".
Status set_parameter(SynthesisSettings& settings, std::string_view name, std::string_view text);
// The value as text that set_parameter reads back to the same value ("0.1", "on", "none").
std::string parameter_text(const SynthesisSettings& settings, const Parameter& parameter);
// The default (from a default-constructed SynthesisSettings) as text.
std::string default_text(const Parameter& parameter);
// The accepted values: "1..1000 frames", "pixel, patch, tile, pca, joint or multiscale", "on or off",
// "comma-separated, each -10..10 sigma, at most 4096, or none".
std::string range_text(const Parameter& parameter);
// The CLI's help line: "pixel/joint: previous frames compared [1..1000 frames; default 20]".
std::string help_text(const Parameter& parameter);

}  // namespace motex
