// Captures OpenEXRCore's per-context error callback as text.
#include "io/exr_core/exr_core_error.h"

namespace pf {

std::string& lastExrCoreError() {
  thread_local std::string message;
  return message;
}

void captureExrCoreError(exr_const_context_t, exr_result_t code, const char* message) {
  lastExrCoreError() = message ? message : exr_get_default_error_message(code);
}

}  // namespace pf
