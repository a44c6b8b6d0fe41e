// save_loop: the victim of test_atomic_save. Loads two motions, then saves them alternately
// (A, B, A, ...) to one target through save_motion (so through write_file_atomic) until it is
// killed. Prints "ready" once both are loaded, so the killer aims at saves, not at loading.
//   save_loop TARGET A B          loop forever
//   save_loop TARGET A B --once   save A once and exit (cleans what killed runs left)
#include <cstdio>
#include <cstring>
#include <string>

#include "core/io/motion_file.h"

int main(int argc, char** argv) {
    using namespace motex;
    if (argc < 4) {
        std::fprintf(stderr, "usage: save_loop TARGET A B [--once]\n");
        return 2;
    }
    const std::string target = argv[1];
    Result<Motion> a = load_motion(argv[2]);
    Result<Motion> b = load_motion(argv[3]);
    if (!a || !b) {
        std::fprintf(stderr, "%s\n", (!a ? a.error() : b.error()).to_string().c_str());
        return 1;
    }
    const bool once = argc > 4 && std::strcmp(argv[4], "--once") == 0;
    std::printf("ready\n");
    std::fflush(stdout);
    for (unsigned long long i = 0;; ++i) {
        if (Status saved = save_motion(i % 2 == 0 ? *a : *b, target); !saved) {
            std::fprintf(stderr, "%s\n", saved.error().to_string().c_str());
            return 1;
        }
        if (once) return 0;
    }
}
