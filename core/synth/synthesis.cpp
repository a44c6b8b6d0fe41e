#include "core/synth/synthesis.h"

#include <chrono>
#include <utility>

#include "core/synth/joint.h"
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

Error synthesis_error(const std::string& message) { return Error{"", 0, 0, message}; }

bool cancelled(const std::atomic<bool>* cancel) { return cancel && cancel->load(std::memory_order_relaxed); }

// Clips must be searchable together and long enough to hold one neighbourhood or overlap.
std::string check_clips(const std::vector<Motion>& clips) {
    if (clips.empty()) return "expected at least one clip";
    std::vector<const Motion*> pointers;
    for (const Motion& clip : clips) {
        if (clip.frame_count() < 2) return "expected clips of at least 2 frames";
        if (clip.skeleton.joint_count() == 0) return "expected clips with joints";
        pointers.push_back(&clip);
    }
    return check_same_skeleton(pointers);
}

// The settings of each per-sample method (max_run and pixel's threads left at their defaults).
PixelParams pixel_params(const SynthesisSettings& s) {
    PixelParams p;
    p.frames = s.frames;
    p.neighborhood = s.neighborhood;
    p.weighting = s.weighting;
    p.top_k = s.top_k;
    p.physical_radius = s.physical_radius;
    p.epsilon = s.epsilon;
    p.brute_force = s.brute_force;
    p.seed = s.seed;
    return p;
}

JointParams joint_params(const SynthesisSettings& s) {
    JointParams p;
    p.frames = s.frames;
    p.neighborhood = s.neighborhood;
    p.weighting = s.weighting;
    p.top_k = s.top_k;
    p.physical_radius = s.physical_radius;
    p.epsilon = s.epsilon;
    p.seed = s.seed;
    return p;
}

// Strides only for the methods built on them.
Result<std::vector<std::vector<Stride>>> strides_for(const std::vector<Motion>& clips,
                                                     const SynthesisSettings& settings) {
    if (settings.method != Method::Tile && settings.method != Method::Pca) return std::vector<std::vector<Stride>>{};
    return clip_strides(clips, settings.boundaries);
}

Result<MethodOutput> run_method(const std::vector<Motion>& clips, const std::vector<Texture>& textures,
                                const std::vector<std::vector<Stride>>& strides, const SynthesisSettings& settings) {
    const Skeleton& skeleton = clips.front().skeleton;
    switch (settings.method) {
        case Method::Pixel: {
            RunControl control;  // never cancelled: synthesize() checks its flag between stages
            return synthesize_pixel({skeleton, textures, strides}, pixel_params(settings), control);
        }
        case Method::Patch: return synthesize_patch(skeleton, textures, settings);
        case Method::Tile: return synthesize_tile(skeleton, textures, strides, settings);
        case Method::Pca: return synthesize_pca(skeleton, textures, strides, settings);
        case Method::Joint: {
            RunControl control;  // never cancelled: synthesize() checks its flag between stages
            return synthesize_joint({skeleton, textures, strides}, joint_params(settings), control);
        }
    }
    return synthesis_error("expected a method");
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
                                   const std::atomic<bool>* cancel) {
    if (const std::string problem = check_clips(clips); !problem.empty()) return synthesis_error(problem);
    SynthesisResult result;
    StageClock clock(result.timings_ms);

    Result<std::vector<std::vector<Stride>>> strides = strides_for(clips, settings);
    if (!strides) return strides.error();
    std::vector<Texture> textures;
    textures.reserve(clips.size());
    for (const Motion& clip : clips) textures.push_back(make_texture(clip));
    clock.lap("analysis_ms");
    if (cancelled(cancel)) return synthesis_error("cancelled");

    Result<MethodOutput> output = run_method(clips, textures, *strides, settings);
    if (!output) return output.error();
    clock.lap("method_ms");
    if (cancelled(cancel)) return synthesis_error("cancelled");

    result.motion = make_motion(output_texture(textures.front(), output->values), clips.front());
    result.output = std::move(*output);
    clock.lap("decode_ms");

    if (settings.cleanup) {
        Result<CleanupReport> report = cleanup_feet(result.motion);
        if (!report) return report.error();
        result.cleanup = std::move(*report);
        clock.lap("cleanup_ms");
    }
    return result;
}

}  // namespace motex
