// libFuzzer target: project file JSON -> parse_project. An accepted project must write back
// to text that parses to the same state.
#include "app/model/project_file.h"
#include "fuzz_support.h"

using namespace motex;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = "/nonexistent-motex-fuzz/project.motex.json";
    Result<app::ProjectFile> project = app::parse_project(fuzz::as_text(data, size), path);
    if (!project) {
        fuzz::expect(!project.error().message.empty(), "an error without a message");
        return 0;
    }
    const std::string text = app::project_json(project->state, path, project->autosave_of);
    Result<app::ProjectFile> back = app::parse_project(text, path);
    fuzz::expect(back.ok(), "project_json wrote a project parse_project rejects");
    fuzz::expect(back->state == project->state, "project round trip changed the state");
    return 0;
}
