#include "app/document.h"

#include <algorithm>
#include <limits>

#include "core/io/motion_file.h"

namespace motex::app {

glm::vec3 Document::root_position(int t) const {
    if (poses.frame_count() == 0 || poses.joint_count() == 0) return glm::vec3(0.0f);
    return frame.to_world(poses.at(std::clamp(t, 0, poses.frame_count() - 1), 0).position);
}

namespace {

void measure_figure(Document& doc) {
    float lowest = std::numeric_limits<float>::max(), highest = std::numeric_limits<float>::lowest();
    double root_sum = 0.0;
    for (int t = 0; t < doc.poses.frame_count(); ++t) {
        for (int j = 0; j < doc.poses.joint_count(); ++j) {
            const float y = doc.frame.to_world(doc.poses.at(t, j).position).y;
            lowest = std::min(lowest, y);
            highest = std::max(highest, y);
        }
        root_sum += doc.root_position(t).y;
    }
    doc.figure_height = std::max(highest - lowest, 0.1f);
    doc.root_height = float(root_sum / doc.poses.frame_count());
    doc.travel = doc.root_position(doc.frame_count() - 1) - doc.root_position(0);
    doc.travel.y = 0.0f;
}

}  // namespace

Result<Document> load_document(const std::string& path) {
    Result<Motion> motion = load_motion(path);
    if (!motion) return motion.error();
    return make_document(path, std::move(*motion));
}

Result<Document> make_document(const std::string& path, Motion motion) {
    if (motion.frame_count() == 0) return make_error(path, "expected at least one frame of motion, found none");
    if (motion.skeleton.joint_count() == 0) return make_error(path, "expected at least one joint, found none");
    if (Status valid = motion.validate(); !valid) return make_error(path, valid.error().message);

    Document doc;
    doc.path = path;
    doc.motion = std::move(motion);
    doc.poses = forward_kinematics(doc.motion);
    doc.frame = render::world_frame_of(doc.motion);
    measure_figure(doc);
    return doc;
}

}  // namespace motex::app
