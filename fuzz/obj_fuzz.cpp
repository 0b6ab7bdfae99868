// Fuzz target: the OBJ/MTL loader. The input is an OBJ; the text after a line "#MTL" is
// written beside it as fuzz.mtl, which the OBJ can name with `mtllib fuzz.mtl`.
#include <cstdint>
#include <string>

#include "fuzz/fuzz_support.h"
#include "scene/obj_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t split = input.find("\n#MTL\n");
  const std::string obj = split == std::string::npos ? input : input.substr(0, split + 1);
  const std::string mtl = split == std::string::npos ? "" : input.substr(split + 6);
  pf::fuzz::writeScratch("fuzz.mtl", reinterpret_cast<const uint8_t*>(mtl.data()), mtl.size());
  const std::string path =
      pf::fuzz::writeScratch("fuzz.obj", reinterpret_cast<const uint8_t*>(obj.data()), obj.size());
  PF_FUZZ_GUARD("obj_fuzz", false, pf::loadObj(path));
  return 0;
}
