// The one translation unit that compiles tinygltf's implementation (STYLE.md rule 7).
//
// stb_image / stb_image_write are NOT implemented here: Debian's libstb (pkg-config stb,
// which core links as PkgConfig::STB, and which Debian's libimgui.a also depends on) already
// defines every stbi_* symbol, so defining STB_IMAGE_IMPLEMENTATION here would give the app
// duplicate symbols at link time. tinygltf only needs the declarations from the headers.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
