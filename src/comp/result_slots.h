// Liveness of a compiled recipe's results: each result's last reader is known when the
// recipe is compiled, so its strip buffer is handed to a later result once that step ran.
// The buffers a strip needs then follow the results alive at once, not the operation count
// (a 20 000-operation recipe that chains one result needs two buffers, not 20 000).
#pragma once

#include <vector>

namespace pf {

struct CompProgram;

struct ResultSlots {
  std::vector<int> slotOf;        // per result: the buffer it is computed into
  std::vector<int> slotChannels;  // per buffer: the most channels of the results it holds
};

// Slots for program.steps in their order; the output's result is never given away.
ResultSlots assignResultSlots(const CompProgram& program);

}  // namespace pf
