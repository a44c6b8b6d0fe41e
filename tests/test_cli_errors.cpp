// Every error motex-cli gives on a bad input names that input: a missing file, an unknown
// extension, broken BVH, AMC, ASF and glTF text, a clip too short for the method, a clip
// without strides, bad flag values, a batch with a bad input; through every command. And a
// capture cut short loads with a warning naming its line, in every command.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/io/text_scanner.h"
#include "support.h"

using namespace motex;
using namespace motex::test;
namespace fs = std::filesystem;

namespace {

struct BadCase {
    std::string arguments;  // already shell-quoted
    std::string named;      // what stderr must contain: the file (with line and column where known)
    int exit_code;
};

std::string read_text(const std::string& path) {
    std::string text;
    REQUIRE(read_text_file(path, text).ok());
    return text;
}

// 07_05 cut inside its row 41 (line 228): the complete 40 rows load, the last one is left out.
std::string cut_walk() {
    const std::string text = read_text(mocap("cmu-bvh/motion-viewer/07_05.bvh"));
    size_t at = 0;
    for (int line = 1; line < 228; ++line) at = text.find('\n', at) + 1;
    return text.substr(0, at + 100);
}

// The first `rows` rows of 07_05: too short for any method.
std::string short_walk(int rows) {
    const std::string text = read_text(mocap("cmu-bvh/motion-viewer/07_05.bvh"));
    size_t at = 0;
    for (int line = 1; line <= 187 + rows; ++line) at = text.find('\n', at) + 1;
    return text.substr(0, at);
}

}  // namespace

TEST_CASE("every error on a bad input names the file", "[cli][errors]") {
    const std::string dir = scratch_dir("cli-errors");
    const std::string walk = mocap("cmu-bvh/motion-viewer/07_05.bvh");
    const std::string asf = mocap("cmu-amc/mocapPlayer/07-walk.asf");
    const std::string missing = dir + "/missing.bvh";
    const std::string unknown = dir + "/walk.xyz";
    const std::string bad_bvh = dir + "/bad.bvh";
    const std::string bad_amc = dir + "/amc/bad.amc";
    const std::string bad_asf = dir + "/bad.asf";
    const std::string bad_gltf = dir + "/bad.gltf";
    const std::string short_bvh = dir + "/short.bvh";
    const std::string standing = dir + "/standing.bvh";
    const std::string batch_in = dir + "/batch";
    fs::create_directories(dir + "/amc");
    fs::create_directories(batch_in);
    REQUIRE(write_file_atomic(unknown, "HIERARCHY\n").ok());
    REQUIRE(write_file_atomic(bad_bvh, "HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 0\n\tCHANNELS 0\n}\n").ok());
    fs::create_symlink(asf, dir + "/amc/07-walk.asf");
    REQUIRE(write_file_atomic(bad_amc, ":DEGREES\n1\nroot 1 2 3 4 5 6\nlfemur 1 2 x\n2\n").ok());
    REQUIRE(write_file_atomic(bad_asf, ":version 1.10\n:name x\n:units\n  mass 1\n:root\n  order TX\n").ok());
    REQUIRE(write_file_atomic(bad_gltf, "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [}").ok());
    REQUIRE(write_file_atomic(short_bvh, short_walk(12)).ok());
    // One standing pose, repeated: a clip without strides.
    std::string still = short_walk(1);
    const std::string pose = still.substr(still.rfind('\n', still.size() - 2) + 1);
    for (int i = 0; i < 300; ++i) still += pose;
    still.replace(still.find("Frames: 518"), 11, "Frames: 301");
    REQUIRE(write_file_atomic(standing, still).ok());
    fs::create_symlink(walk, batch_in + "/07_05.bvh");
    REQUIRE(write_file_atomic(batch_in + "/broken.bvh", "HIERARCHY\nROOT Hips\n{\n").ok());
    const std::string out = shell_quote(dir + "/out.bvh");
    const std::string q_walk = shell_quote(walk);

    const std::vector<BadCase> cases = {
        {"info " + shell_quote(missing), missing + ": error: cannot open file", 1},
        {"info " + shell_quote(unknown), unknown + ": error: expected a .bvh, .amc, .gltf or .glb file", 1},
        {"info " + shell_quote(bad_bvh), bad_bvh + ":5:2: error: expected a number", 1},
        {"info " + shell_quote(bad_amc), bad_amc + ":4:", 1},
        {"info " + shell_quote(bad_amc) + " --asf " + shell_quote(bad_asf), bad_asf + ":", 1},
        {"info " + shell_quote(bad_gltf), bad_gltf + ":1:", 1},
        {"analyze " + shell_quote(bad_bvh), bad_bvh + ":5:2:", 1},
        {"analyze " + q_walk + " " + shell_quote(missing), missing + ": error:", 1},
        {"convert " + shell_quote(bad_bvh) + " " + out, bad_bvh + ":5:2:", 1},
        {"convert " + q_walk + " " + shell_quote(dir + "/out.fbx"), dir + "/out.fbx: error: expected an output file",
         1},
        {"convert " + q_walk + " " + shell_quote(dir + "/no/such/dir/out.bvh"), dir + "/no/such/dir/out.bvh", 1},
        {"fk " + shell_quote(bad_gltf) + " --frames 0", bad_gltf + ":1:", 1},
        {"fk " + q_walk + " --frames 9999", walk + ": error: --frames:", 2},
        {"image " + shell_quote(missing) + " --png " + shell_quote(dir + "/x.png"), missing + ": error:", 1},
        {"image " + q_walk + " --png " + shell_quote(dir + "/no/such/x.png"), dir + "/no/such/x.png", 1},
        {"correlation " + shell_quote(bad_amc), bad_amc + ":4:", 1},
        {"loop " + shell_quote(bad_bvh) + " -o " + out, bad_bvh + ":5:2:", 1},
        {"loop " + shell_quote(short_bvh) + " -o " + out, short_bvh + ": error:", 1},
        {"loop " + q_walk + " -o " + out + " --boundaries 5000", walk + ": error: --boundaries:", 1},
        {"synth " + shell_quote(bad_bvh) + " -o " + out, bad_bvh + ":5:2:", 1},
        {"synth " + shell_quote(short_bvh) + " -o " + out + " --method patch", short_bvh + ": error: expected", 1},
        {"synth " + shell_quote(short_bvh) + " -o " + out + " --method pixel", short_bvh + ": error: pixel: expected",
         1},
        {"synth " + shell_quote(standing) + " -o " + out + " --method tile", standing + ": error: expected", 1},
        {"synth " + shell_quote(standing) + " -o " + out + " --method pca", standing + ": error: expected", 1},
        {"synth " + q_walk + " " + shell_quote(bad_amc) + " -o " + out, bad_amc + ":4:", 1},
        {"synth " + q_walk + " -o " + out + " --boundaries 1,5000", walk + ": error: --boundaries:", 2},
        {"synth " + q_walk + " -o " + out + " --frames -5", "--frames", 2},
        {"synth " + q_walk + " -o " + out + " --method nonsense", "--method", 2},
        {"batch " + shell_quote(batch_in) + " --out-dir " + shell_quote(dir + "/batch-out"),
         batch_in + "/broken.bvh:4:1: error:", 1},
    };
    for (const BadCase& c : cases) {
        INFO("motex-cli " << c.arguments);
        const CommandResult r = run_cli(c.arguments);
        INFO("stderr: " << r.err);
        CHECK(r.exit_code == c.exit_code);
        CHECK(r.err.find(c.named) != std::string::npos);
        CHECK(r.err.find("<input>") == std::string::npos);
    }
}

TEST_CASE("a capture cut short loads in every command, with a warning naming its line", "[cli][errors][cut]") {
    const std::string dir = scratch_dir("cli-cut");
    const std::string cut = dir + "/cut.bvh";
    REQUIRE(write_file_atomic(cut, cut_walk()).ok());
    // Frames: says 518; the first row is cgspeed's rest pose, left out by the engine commands.
    const std::string warning =
        cut + ":228: warning: the last frame is cut short (13 of 96 values); kept 40 frames (Frames: says 518)";
    const std::string q = shell_quote(cut);
    const CommandResult info = run_cli("info " + q);
    CHECK(info.exit_code == 0);
    CHECK(info.out.find("warning     " + warning) != std::string::npos);
    const CommandResult analyze = run_cli("analyze " + q);
    CHECK(analyze.exit_code == 0);
    CHECK(analyze.out.find("warning     " + warning) != std::string::npos);
    for (const std::string& command :
         {"convert " + q + " " + shell_quote(dir + "/out.glb"), "fk " + q + " --frames 0",
          "image " + q + " --png " + shell_quote(dir + "/cut.png"), "correlation " + q,
          "synth " + q + " -o " + shell_quote(dir + "/synth.bvh") + " --method patch --frames 60",
          "loop " + q + " -o " + shell_quote(dir + "/loop.bvh") + " --strides 1"}) {
        INFO("motex-cli " << command);
        const CommandResult r = run_cli(command);
        INFO("stderr: " << r.err);
        CHECK(r.err.find(warning) != std::string::npos);
    }
}
