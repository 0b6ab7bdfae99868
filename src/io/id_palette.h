// The colour of an id value, the same in the contact sheet and the diff thumbnails.
#pragma once

#include <array>

namespace pf {

// 0 (no object) and non-finite values are black; any other id gets a colour hashed from
// its integer value (the float is rounded), each component in [0.25, 1] so no id is black.
// Display-referred: quantize as is, without a view transform.
std::array<float, 3> idColor(float id);

// A Cryptomatte id (a float whose bits are a name's hash): a colour from its bits, in the
// same [0.25, 1] range; 0 (no name) is black.
std::array<float, 3> cryptomatteIdColor(float id);

}  // namespace pf
