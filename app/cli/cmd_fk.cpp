// `motex-cli fk`: world joint positions at chosen frames.
#include <fmt/format.h>

#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "core/fk.h"
#include "core/io/frame_list.h"

namespace motex::cli {

namespace {

struct FkOptions {
    InputOptions input;
    std::string frames;
    bool json = false;
};

nlohmann::json positions_json(const Skeleton& skeleton, std::span<const JointTransform> world) {
    nlohmann::json positions = nlohmann::json::object();
    for (int j = 0; j < skeleton.joint_count(); ++j) {
        const Vec3& p = world[j].position;
        positions[skeleton.joints[j].name] = {p.x, p.y, p.z};
    }
    return positions;
}

void print_frame_text(const Skeleton& skeleton, int frame, std::span<const JointTransform> world) {
    fmt::print("frame {}\n", frame);
    for (int j = 0; j < skeleton.joint_count(); ++j) {
        const Vec3& p = world[j].position;
        fmt::print("  {:<24} {:>12.5f} {:>12.5f} {:>12.5f}\n", skeleton.joints[j].name, p.x, p.y, p.z);
    }
}

int run_fk(const FkOptions& options) {
    Result<Motion> motion = load_motion(options.input.file, options.input.load_options());
    if (!motion) return report(motion.error());
    print_warnings(*motion);
    Result<std::vector<int>> frames = parse_frame_list(options.frames, motion->frame_count());
    if (!frames) {
        fmt::print(stderr, "{}\n", Error{options.input.file, 0, 0, "--frames: " + frames.error().message}.to_string());
        return kExitBadUsage;
    }
    const Skeleton& skeleton = motion->skeleton;
    std::vector<JointTransform> world(skeleton.joints.size());
    nlohmann::json frames_json = nlohmann::json::array();
    for (int f : *frames) {
        world_transforms(skeleton, frame_span(motion->frames, f), world);
        if (options.json)
            frames_json.push_back({{"frame", f}, {"positions", positions_json(skeleton, world)}});
        else
            print_frame_text(skeleton, f, world);
    }
    if (options.json) fmt::print("{}\n", nlohmann::json{{"unit", motion->unit.name}, {"frames", frames_json}}.dump(2));
    return kExitOk;
}

}  // namespace

Command add_fk_command(CLI::App& app) {
    auto options = std::make_shared<FkOptions>();
    CLI::App* command = app.add_subcommand("fk",
                                           "World position of every joint and end site (named <parent>_end) at the "
                                           "given frames, in the file's units and axes");
    options->input.add_to(*command);
    command->add_option("--frames", options->frames, "Frames, 0 = the file's first: 0,10,20 or 0-100 or 0-500:50")
        ->required();
    command->add_flag("--json", options->json,
                      "Print JSON: {\"unit\":..., \"frames\":[{\"frame\":0,\"positions\":{...}}]}");
    return {command, [options]() { return run_fk(*options); }};
}

}  // namespace motex::cli
