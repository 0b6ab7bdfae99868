// The OpenImageIO module (io/oiio_module/oiio_library.h), loaded on first use so that a
// process which never needs libOpenImageIO never pays for loading its 258 dependencies.
#pragma once

#include "io/oiio_module/oiio_library.h"

namespace pf {

// Loads libpassforge_oiio.so on the first call (thread-safe) and returns its library: the
// file $PASSFORGE_OIIO_MODULE names when set, else the one beside the executable or library
// that holds this code, else the one where the build put it.
// Throws RuntimeError naming every file tried and why it did not load.
const oiio::Library& oiioLibrary();

}  // namespace pf
