#pragma once
// The open document: one motion plus what the viewer derives from it once on load (FK of
// every frame, the conversion to the render world, how big the figure is, where it walks).
// The editable part (marks, trims, parameters) is not here but in the Editor's DocumentState
// (app/model/editor.h); a Document is rebuilt from it when the clip or the in-place flag changes.
#include <glm/glm.hpp>
#include <string>

#include "core/error.h"
#include "core/fk.h"
#include "core/motion.h"
#include "render/world_frame.h"

namespace motex::app {

struct Document {
    std::string path;
    Motion motion;
    PoseTrack poses;             // world transforms of every joint at every frame (motion units)
    render::WorldFrame frame;    // motion units/axes -> metres, Y up
    float figure_height = 1.7f;  // metres, tallest joint above the lowest over the clip
    float root_height = 0.9f;    // metres, mean height of the root over the clip
    glm::vec3 travel{0.0f};      // metres, root displacement from the first frame to the last

    int frame_count() const { return motion.frame_count(); }
    // Root position of frame t in the render world.
    glm::vec3 root_position(int t) const;
};

// Loads any format core's load_motion reads and derives the viewer data. Fails with the
// loader's error, or when the motion has no frames or no joints.
Result<Document> load_document(const std::string& path);
// The viewer data of an already loaded `motion` (the editor's clip, in place or not) shown
// under the name `path`. Fails when the motion has no frames or no joints.
Result<Document> make_document(const std::string& path, Motion motion);

}  // namespace motex::app
