#include "core/synth/synthesis.h"

#include <chrono>
#include <utility>

#include "core/synth/joint.h"
#include "core/synth/multiscale.h"
#include "core/synth/patch.h"
#include "core/synth/pca.h"
#include "core/synth/pixel.h"
#include "core/synth/tile.h"

namespace motex {

namespace {

class StageClock {
public:
    explicit StageClock(std::map<std::string, double>& timings) : m_timings(timings) {}
    void lap(const std::string& stage) {
        const auto now = std::chrono::steady_clock::now();
        m_timings[stage] = std::chrono::duration<double, std::milli>(now - m_last).count();
        m_last = now;
    }

private:
    std::map<std::string, double>& m_timings;
    std::chrono::steady_clock::time_point m_last = std::chrono::steady_clock::now();
};

// The share of the run's progress each stage covers: the method does nearly all the work.
constexpr double kAnalysisEnd = 0.05, kMethodEnd = 0.9, kDecodeEnd = 0.95;

// Clips must be searchable together and long enough to hold one neighbourhood or overlap.
Status check_clips(const std::vector<Motion>& clips) {
    if (clips.empty()) return engine_error("expected at least one clip");
    std::vector<const Motion*> pointers;
    for (const Motion& clip : clips) {
        if (clip.frame_count() < 2) return engine_error("expected clips of at least 2 frames");
        if (clip.skeleton.joint_count() == 0) return engine_error("expected clips with joints");
        pointers.push_back(&clip);
    }
    return check_same_skeleton(pointers);
}

// The settings the two per-sample methods share (max_run and pixel's threads left at their
// defaults; the transition's seconds become frames at the input's rate in the search).
template <class Params>
Params per_sample_params(const SynthesisSettings& s) {
    Params p;
    p.frames = s.frames;
    p.neighborhood = s.neighborhood;
    p.weighting = s.weighting;
    p.top_k = s.top_k;
    p.physical_radius = s.physical_radius;
    p.epsilon = s.epsilon;
    p.seed = s.seed;
    p.transition = s.transition;
    return p;
}

PixelParams pixel_params(const SynthesisSettings& s) {
    PixelParams p = per_sample_params<PixelParams>(s);
    p.brute_force = s.brute_force;
    return p;
}

JointParams joint_params(const SynthesisSettings& s) { return per_sample_params<JointParams>(s); }

// Strides only for the methods built on them.
Result<std::vector<std::vector<Stride>>> strides_for(const std::vector<Motion>& clips,
                                                     const SynthesisSettings& settings) {
    if (settings.method != Method::Tile && settings.method != Method::Pca) return std::vector<std::vector<Stride>>{};
    return clip_strides(clips, settings.boundaries);
}

// The settings the three joining methods share.
template <class Params>
Params join_params(const SynthesisSettings& s) {
    Params p;
    p.frames = s.frames;
    p.seed = s.seed;
    p.overlap = s.overlap;
    p.blend = s.blend;
    return p;
}

PatchParams patch_params(const SynthesisSettings& s) {
    PatchParams p = join_params<PatchParams>(s);
    p.patch_frames = s.patch_frames;
    p.min_jump = s.min_jump;
    p.epsilon = s.epsilon;
    return p;
}

TileParams tile_params(const SynthesisSettings& s) {
    TileParams p = join_params<TileParams>(s);
    p.stride_order = s.stride_order;
    return p;
}

PcaSynthesisParams pca_params(const SynthesisSettings& s) {
    PcaSynthesisParams p = join_params<PcaSynthesisParams>(s);
    p.coefficients = s.pca_coefficients;
    return p;
}

MultiscaleParams multiscale_params(const SynthesisSettings& s) {
    MultiscaleParams p;
    p.frames = s.frames;
    p.seed = s.seed;
    p.patch_seconds = s.patch_seconds;
    p.coarse_patches = s.coarse_patches;
    p.rounds = s.rounds;
    p.alpha = s.alpha;
    return p;
}

Result<MethodOutput> run_method(const MethodInput& input, const SynthesisSettings& settings, RunControl& control) {
    switch (settings.method) {
        case Method::Pixel:
            return synthesize_pixel(input, pixel_params(settings), control);
        case Method::Patch:
            return synthesize_patch(input, patch_params(settings), control);
        case Method::Tile:
            return synthesize_tile(input, tile_params(settings), control);
        case Method::Pca:
            return synthesize_pca(input, pca_params(settings), control);
        case Method::Joint:
            return synthesize_joint(input, joint_params(settings), control);
        case Method::Multiscale:
            return synthesize_multiscale(input, multiscale_params(settings), control);
    }
    return engine_error("expected a method");
}

Texture output_texture(const Texture& first_input, TextureMatrix values) {
    Texture out;
    out.values = std::move(values);
    out.columns = first_input.columns;
    out.fps = first_input.fps;
    out.root_joint = first_input.root_joint;
    out.start_position = first_input.start_position;
    out.start_heading = first_input.start_heading;
    return out;
}

}  // namespace

Result<SynthesisResult> synthesize(const std::vector<Motion>& clips, const SynthesisSettings& settings,
                                   RunControl* control) {
    RunControl own_control;
    RunControl& run = control ? *control : own_control;
    if (Status valid = validate(settings); !valid) return valid.error();
    if (Status ok = check_clips(clips); !ok) return ok.error();
    SynthesisResult result;
    StageClock clock(result.timings_ms);

    run.enter_stage(0.0, kAnalysisEnd);
    Result<std::vector<std::vector<Stride>>> strides = strides_for(clips, settings);
    if (!strides) return strides.error();
    std::vector<Texture> textures;
    textures.reserve(clips.size());
    for (const Motion& clip : clips) textures.push_back(make_texture(clip));
    clock.lap("analysis_ms");
    if (!run.step(1, 1)) return cancelled_error();

    run.enter_stage(kAnalysisEnd, kMethodEnd);
    Result<MethodOutput> output = run_method(MethodInput{clips.front().skeleton, textures, *strides}, settings, run);
    if (!output) return output.error();
    clock.lap("method_ms");
    if (!run.step(1, 1)) return cancelled_error();

    run.enter_stage(kMethodEnd, settings.cleanup ? kDecodeEnd : 1.0);
    result.motion = make_motion(output_texture(textures.front(), output->values), clips.front());
    result.output = std::move(*output);
    clock.lap("decode_ms");
    if (!run.step(1, 1)) return cancelled_error();

    if (settings.cleanup) {
        run.enter_stage(kDecodeEnd, 1.0);
        Result<CleanupReport> report = cleanup_feet(result.motion, {}, &run);
        if (!report) return report.error();
        result.cleanup = std::move(*report);
        clock.lap("cleanup_ms");
    }
    return result;
}

}  // namespace motex
