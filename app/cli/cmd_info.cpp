// `motex-cli info`: what a motion file holds.
#include <fmt/format.h>

#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"

namespace motex::cli {

namespace {

struct InfoOptions {
    InputOptions input;
    bool json = false;
};

std::vector<std::string> joint_names(const Skeleton& skeleton) {
    std::vector<std::string> names;
    for (const Joint& j : skeleton.joints)
        if (!j.is_end_site) names.push_back(j.name);
    return names;
}

const char* up_axis_name(UpAxis up) { return up == UpAxis::Y ? "Y" : "Z"; }

nlohmann::json info_json(const Motion& m) {
    return {
        {"format", m.source_format},
        {"frames", m.frame_count()},
        {"fps", m.fps},
        {"frame_time", m.frame_time()},
        {"duration", m.duration()},
        {"joints", m.skeleton.animated_joint_count()},
        {"end_sites", m.skeleton.joint_count() - m.skeleton.animated_joint_count()},
        {"channels", m.channel_count()},
        {"unit", m.unit.name},
        {"unit_detected", m.unit.detected},
        {"metres_per_unit", m.unit.metres_per_unit},
        {"up_axis", up_axis_name(m.up_axis)},
        {"joint_names", joint_names(m.skeleton)},
        {"warnings", m.warnings},
    };
}

void print_info_text(const std::string& file, const Motion& m) {
    const int end_sites = m.skeleton.joint_count() - m.skeleton.animated_joint_count();
    fmt::print("file        {}\n", file);
    fmt::print("format      {}\n", m.source_format);
    fmt::print("frames      {}\n", m.frame_count());
    fmt::print("fps         {:g} (frame time {:.7g} s, duration {:.3f} s)\n", m.fps, m.frame_time(), m.duration());
    fmt::print("joints      {} (+{} end sites)\n", m.skeleton.animated_joint_count(), end_sites);
    fmt::print("channels    {}\n", m.channel_count());
    fmt::print("unit        {} ({}1 unit = {:.6g} m)\n", m.unit.name,
               m.unit.detected ? "detected from the skeleton's height; " : "", m.unit.metres_per_unit);
    fmt::print("up axis     {}\n", up_axis_name(m.up_axis));
    fmt::print("joint names {}\n", fmt::join(joint_names(m.skeleton), ", "));
    if (m.warnings.empty()) fmt::print("warnings    none\n");
    for (const std::string& w : m.warnings) fmt::print("warning     {}\n", w);
}

}  // namespace

Command add_info_command(CLI::App& app) {
    auto options = std::make_shared<InfoOptions>();
    CLI::App* command =
        app.add_subcommand("info", "Format, frames, frame rate, joints, channels, unit, up axis, warnings");
    options->input.add_to(*command);
    command->add_flag("--json", options->json, "Print JSON instead of text");
    return {command, [options]() {
                Result<Motion> motion = load_motion(options->input.file, options->input.load_options());
                if (!motion) return report(motion.error());
                if (options->json)
                    fmt::print("{}\n", info_json(*motion).dump(2));
                else
                    print_info_text(options->input.file, *motion);
                return kExitOk;
            }};
}

}  // namespace motex::cli
