#include "core/io/motion_file.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/bake_axes.h"
#include "core/io/asf_amc.h"
#include "core/io/bvh.h"
#include "core/io/gltf.h"
#include "core/io/text_scanner.h"

namespace motex {

namespace {

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

// CMU names a take <subject>_<take>[-what].amc and its skeleton <subject>[-what].asf: the
// leading part of the name up to the first '_' or '-'.
std::string subject_of(const std::string& path) {
    const std::string stem = std::filesystem::path(path).stem().string();
    return stem.substr(0, stem.find_first_of("_-"));
}

// An .amc names no skeleton; CMU keeps one .asf per subject beside its takes (several
// subjects may share a folder: the take's subject then picks its own).
Result<std::string> skeleton_beside(const std::string& amc_path) {
    namespace fs = std::filesystem;
    const fs::path folder = fs::path(amc_path).has_parent_path() ? fs::path(amc_path).parent_path() : fs::path(".");
    std::vector<std::string> found;
    std::error_code ec;
    for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec))
        if (entry.is_regular_file(ec) && lower_extension(entry.path().string()) == ".asf")
            found.push_back(entry.path().string());
    if (found.size() == 1) return found.front();
    if (found.empty())
        return make_error(amc_path, "expected an .asf skeleton beside the .amc file; pass one with --asf");
    std::sort(found.begin(), found.end());
    const std::string subject = subject_of(amc_path);
    const auto same_subject = [&](const std::string& asf) { return !subject.empty() && subject_of(asf) == subject; };
    if (std::count_if(found.begin(), found.end(), same_subject) == 1)
        return *std::find_if(found.begin(), found.end(), same_subject);
    std::string names;
    for (const std::string& f : found) names += (names.empty() ? "" : ", ") + fs::path(f).filename().string();
    return make_error(amc_path, "expected one .asf skeleton beside the .amc file, or one named for its subject '" +
                                    subject + "', found " + names + "; choose with --asf");
}

bool has_joint_axes(const Skeleton& skeleton) {
    const Quat identity(1.0, 0.0, 0.0, 0.0);
    return std::any_of(skeleton.joints.begin(), skeleton.joints.end(),
                       [&](const Joint& j) { return std::abs(std::abs(glm::dot(j.axis, identity)) - 1.0) > 1e-12; });
}

bool rotations_are_whole_degrees(const Motion& motion, int frame, bool root_zero) {
    bool any = false;
    for (const Joint& joint : motion.skeleton.joints)
        for (std::size_t k = 0; k < joint.channels.size(); ++k) {
            if (!is_rotation(joint.channels[k])) continue;
            const double v = motion.frames(frame, joint.first_column + static_cast<int>(k));
            if (std::abs(v - std::round(v)) > 1e-9) return false;
            if (root_zero && joint.parent < 0 && v != 0.0) return false;
            any = true;
        }
    return any;
}

Result<Motion> load_any(const std::string& path, const LoadOptions& options) {
    const std::string ext = lower_extension(path);
    if (ext == ".bvh") return load_bvh(path);
    if (ext == ".amc") {
        std::string asf = options.asf;
        if (asf.empty()) {
            Result<std::string> found = skeleton_beside(path);
            if (!found) return found.error();
            asf = *found;
        }
        return load_amc(path, asf, options.fps > 0.0 ? options.fps : 120.0);
    }
    if (ext == ".gltf" || ext == ".glb") {
        GltfImportOptions gltf;
        if (options.fps > 0.0) gltf.fps = options.fps;
        return load_gltf(path, gltf);
    }
    if (ext == ".asf")
        return make_error(
            path, "expected a motion file; an .asf holds only a skeleton: open the .amc and pass this file with --asf");
    return make_error(path, "expected a .bvh, .amc, .gltf or .glb file (unknown extension '" + ext + "')");
}

}  // namespace

bool has_synthetic_rest_frame(const Motion& motion) {
    return motion.frame_count() >= 3 && rotations_are_whole_degrees(motion, 0, true) &&
           !rotations_are_whole_degrees(motion, 1, false);
}

Result<Motion> load_motion(const std::string& path, const LoadOptions& options) {
    Result<Motion> motion = load_any(path, options);
    if (!motion || !options.drop_synthetic_rest_frame || !has_synthetic_rest_frame(*motion)) return motion;
    FrameImage real = motion->frames.bottomRows(motion->frame_count() - 1);
    motion->frames = std::move(real);
    motion->warnings.push_back(
        format_warning(path, "frame 0 is a synthetic rest pose (as the cgspeed BVH conversions add); left out"));
    return motion;
}

Status save_motion(const Motion& motion, const std::string& path) {
    const std::string ext = lower_extension(path);
    if (ext == ".bvh")
        return has_joint_axes(motion.skeleton) ? save_bvh(bake_joint_axes(motion), path) : save_bvh(motion, path);
    if (ext == ".gltf" || ext == ".glb") return save_gltf(motion, path);
    return make_error(path, "expected an output file ending in .bvh, .gltf or .glb");
}

}  // namespace motex
