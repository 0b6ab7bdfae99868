// Fuzz target: the diff threshold parser (a --config document over the built-in defaults).
#include <cstdint>
#include <string>

#include "diff/thresholds.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  PF_FUZZ_GUARD("thresholds_fuzz", false,
                pf::DiffThresholds t =
                    pf::applyDiffConfig(text, "fuzz-thresholds.json", pf::defaultDiffThresholds());
                for (const auto& [name, o] : t.layers) (void)t.forLayer(name, pf::PassClass::Data));
  return 0;
}
