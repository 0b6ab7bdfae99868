// OpenEXRCore reports errors through a per-context callback, not a return string: this
// callback keeps the calling thread's last message for the error that follows.
#pragma once

#include <openexr.h>

#include <string>

namespace pf {

// The last message Core reported on this thread (cleared by the caller before a call).
std::string& lastExrCoreError();

// For exr_context_initializer_t::error_handler_fn.
void captureExrCoreError(exr_const_context_t context, exr_result_t code, const char* message);

}  // namespace pf
