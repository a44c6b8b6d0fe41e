#pragma once
// The synthesis settings: what a user chooses for one run, the same for every method
// (DESIGN.md "Methods"). The facade (core/synth/synthesis.h) maps them to each method's own
// parameters; the CLI, the app, the project file and the report all read and write them.
#include <cstdint>
#include <string>
#include <vector>

namespace motex {

// The largest output length, neighbourhood and overlap any method accepts (they bound what bad
// settings can allocate).
constexpr int kMaxSynthesisFrames = 200000;
constexpr int kMaxNeighborhood = 1000;
constexpr int kMaxOverlapFrames = 2048;

enum class Method { Pixel, Patch, Tile, Pca, Joint };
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
    int top_k = 0;            // correlation weighting: only the k most correlated channels (0 = all)
    int physical_radius = 2;  // physical weighting: channels within this many columns
    double epsilon = 0.1;     // candidates within (1 + epsilon) of the best are drawn from
    bool brute_force = false;  // pixel: the brute-force scan (same output, for checking the fast path)

    // patch, tile, pca joins (paper Sec. 3.2, 3.3)
    int overlap = 20;        // frames of overlap searched and cut in
    int min_jump = 60;       // a piece may not continue within this many frames of where A came from
    int patch_frames = 120;  // length of each patch copied (patch method)
    int blend = 4;           // frames blended around each joint's cut

    // tile and pca (paper Sec. 3.3, 5)
    std::vector<int> stride_order;             // tile: indices of strides to place (empty: random)
    std::vector<double> pca_coefficients;      // pca: per component, in sigma (empty: random)
    std::vector<std::vector<int>> boundaries;  // manual stride boundaries per clip (empty: automatic)

    bool cleanup = false;  // lock planted feet with leg IK afterwards
};

}  // namespace motex
