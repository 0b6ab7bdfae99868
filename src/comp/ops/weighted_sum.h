// The weighted-sum kernel that plus, exposure, gain and remix compile to, and that
// --gain's light-group regrading (comp_program.cpp) uses for its own steps.
#pragma once

#include <vector>

#include "comp/channel_view.h"

namespace pf {

// out = sum_i inputs[i] * weights[i] (per channel), accumulated left to right starting from
// inputs[0] * weights[0], so weights of 1 give exactly the float sum in that order.
StepKernel weightedSumKernel(std::vector<std::vector<float>> weights);

}  // namespace pf
