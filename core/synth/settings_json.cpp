#include "core/synth/settings_json.h"

namespace motex {

nlohmann::json settings_json(const SynthesisSettings& s) {
    return {
        {"method", method_name(s.method)},
        {"frames", s.frames},
        {"seed", s.seed},
        {"neighborhood", s.neighborhood},
        {"weighting", weighting_name(s.weighting)},
        {"top_k", s.top_k},
        {"physical_radius", s.physical_radius},
        {"epsilon", s.epsilon},
        {"brute_force", s.brute_force},
        {"overlap", s.overlap},
        {"min_jump", s.min_jump},
        {"patch_frames", s.patch_frames},
        {"blend", s.blend},
        {"stride_order", s.stride_order},
        {"pca_coefficients", s.pca_coefficients},
        {"boundaries", s.boundaries},
        {"cleanup", s.cleanup},
    };
}

}  // namespace motex
