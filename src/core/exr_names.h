// The names that end up as OpenEXR channel names (light groups, recipe outputs), checked
// where they are read, so a bad one fails with its location before any render or comp
// instead of in the writer after the work ("cannot add channel ...").
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace pf {

// OpenEXR's longest channel name with long names on, which both of passforge's writers
// (OpenImageIO and OpenEXRCore) use: Imf::Name::MAX_LENGTH, EXR_LONGNAME_MAXLEN.
inline constexpr size_t kMaxExrNameBytes = 255;

// Why `name` cannot be part of an EXR channel name to which the writer adds `extraBytes`
// (a light group's "specular_" and ".R"), or "" when it can: it must be non-empty, fit
// kMaxExrNameBytes with them, hold no NUL byte and be valid UTF-8. The text reads after
// the name's location, e.g. "is 300 bytes long; with ... at most 255".
std::string exrNameProblem(std::string_view name, size_t extraBytes = 0);

}  // namespace pf
