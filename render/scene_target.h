#pragma once
// The 3D view's own framebuffer: multisampled colour + depth of the view's size times a
// render scale, resolved into a texture and then composited (stretched, linear filter) into
// the view's rectangle of the frame. Only the scene pays for the samples: the window (and
// ImGui over it) stays single-sampled, and under a CPU rasterizer every sample costs. The
// resolved texture outlives the frame, so an unchanged view can be composited again without
// being drawn.
#include "core/error.h"
#include "render/render_target.h"
#include "render/scene_renderer.h"

namespace motex::render {

class SceneTarget {
public:
    // Empty; the framebuffers are made by the first prepare() (which needs a current context).
    SceneTarget() = default;

    // Makes the target width x height pixels (each clamped to 1..GL_MAX_RENDERBUFFER_SIZE) with
    // `samples` MSAA samples (clamped to 1..GL_MAX_SAMPLES), re-allocating only when either
    // changed. Fails when the driver refuses the framebuffer; the target is then empty.
    Status prepare(int width, int height, int samples);
    // Binds the multisampled framebuffer (with one sample: the texture's) and clears colour and depth; the caller
    // then draws with ViewRect{0, 0, width(), height()}. Remembers the draw framebuffer that
    // was bound, which composite() draws into. Needs a successful prepare().
    void begin();
    // Resolves the samples into the texture and binds the remembered framebuffer back.
    void resolve();
    // Stretches the last resolved picture over `rect` of the framebuffer bound now (linear
    // filtering when sizes differ). Does nothing while the target is empty.
    void composite(const ViewRect& rect) const;

    bool empty() const { return m_set.empty(); }
    int width() const { return m_set.width; }
    int height() const { return m_set.height; }
    int samples() const { return m_set.samples; }
    // The resolved colour (RGBA8), e.g. for ImGui::Image; 0 while empty.
    unsigned int color_texture() const { return m_set.texture.get(); }

private:
    FramebufferSet m_set;
    unsigned int m_outer_framebuffer = 0;  // bound when begin() was called
};

}  // namespace motex::render
