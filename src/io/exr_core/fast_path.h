// Whether the OpenEXRCore + libdeflate fast path (this folder) is compiled in for use.
//
// It exists for OpenEXR 3.1 (Debian 12): its Imf/OIIO path inflates ZIP with zlib, ~2.3x
// slower than libdeflate, and Core 3.1's own unpack cannot decode a subset of a part's
// channels (core_unpack_repro_test.cpp). OpenEXR 3.2 put libdeflate inside Core and fixed
// the unpack, so on 3.2+ the fast path switches itself off here. When the project's
// OpenEXR is 3.2 or newer everywhere, delete src/io/exr_core/ and this gate.
#pragma once

#include <OpenEXR/OpenEXRConfig.h>

namespace pf {

inline constexpr bool kExrCoreFastPath = OPENEXR_VERSION_HEX < 0x03020000;

}  // namespace pf
