#pragma once
// What File > Export... writes: the clip as edited (trimmed, in place when that is on) or the
// last synthesized walk, as .glb, .gltf or .bvh, through core's save_motion (atomic). The
// export dialog and the script's export-as both call run_export.
#include <string>

#include "app/model/editor.h"
#include "core/error.h"
#include "core/motion.h"

namespace motex::app {

enum class ExportSource { Original, Synthesized };
enum class ExportFormat { Glb, Gltf, Bvh };

struct ExportRequest {
    ExportSource source = ExportSource::Original;
    std::string path;  // its extension picks the format
};

// ".glb", ".gltf", ".bvh".
const char* format_extension(ExportFormat format);
// `path` with its extension replaced by the format's ("walk.bvh" -> "walk.glb").
std::string with_format_extension(const std::string& path, ExportFormat format);
// "original" / "synthesized" (the script's words); false when `word` is neither.
bool parse_export_source(const std::string& word, ExportSource& out);

// Writes the chosen motion. `synthesized` is the last synthesized walk (null before the
// first). Returns "wrote PATH (N frames)"; fails when there is nothing to export, on an
// extension other than .glb/.gltf/.bvh, or when the write fails. Nothing is half-written.
Result<std::string> run_export(const ExportRequest& request, const Editor& editor, const Motion* synthesized);

}  // namespace motex::app
