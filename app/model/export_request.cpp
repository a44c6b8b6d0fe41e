#include "app/model/export_request.h"

#include <filesystem>

#include "core/io/motion_file.h"

namespace motex::app {

const char* format_extension(ExportFormat format) {
    switch (format) {
        case ExportFormat::Glb:
            return ".glb";
        case ExportFormat::Gltf:
            return ".gltf";
        case ExportFormat::Bvh:
            return ".bvh";
    }
    return ".glb";
}

std::string with_format_extension(const std::string& path, ExportFormat format) {
    if (path.empty()) return path;
    return std::filesystem::path(path).replace_extension(format_extension(format)).string();
}

bool parse_export_source(const std::string& word, ExportSource& out) {
    if (word == "original")
        out = ExportSource::Original;
    else if (word == "synthesized")
        out = ExportSource::Synthesized;
    else
        return false;
    return true;
}

Result<std::string> run_export(const ExportRequest& request, const Editor& editor, const Motion* synthesized) {
    if (request.path.empty()) return make_error("", "expected a file name to export to");
    int frames = 0;
    if (request.source == ExportSource::Synthesized) {
        if (synthesized == nullptr)
            return make_error("", "expected a synthesized walk to export: press Synthesize first");
        if (Status saved = save_motion(*synthesized, request.path); !saved) return saved.error();
        frames = synthesized->frame_count();
    } else {
        Result<Motion> motion = editor.edited_motion();
        if (!motion) return motion.error();
        if (Status saved = save_motion(*motion, request.path); !saved) return saved.error();
        frames = motion->frame_count();
    }
    return "wrote " + request.path + " (" + std::to_string(frames) + " frames)";
}

}  // namespace motex::app
