// Fuzz target: the glTF reader. The input is written as fuzz.glb when it starts like one
// (the "glTF" magic), else as fuzz.gltf; external buffers and images it names resolve
// beside it. It is read, flattened, and made into a scene document.
#include <cstdint>
#include <string>

#include "fuzz/fuzz_support.h"
#include "scene/gltf_file.h"
#include "scene/gltf_scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const bool binary = size >= 4 && std::string(reinterpret_cast<const char*>(data), 4) == "glTF";
  const std::string path = pf::fuzz::writeScratch(binary ? "fuzz.glb" : "fuzz.gltf", data, size);
  PF_FUZZ_GUARD("gltf_fuzz", false, {
    const pf::GltfFile file(path);
    file.flattened();
    pf::gltfSceneDocument(file, path);
  });
  return 0;
}
