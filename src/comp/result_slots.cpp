// Assigns strip buffers to results from their last readers (see result_slots.h).
#include "comp/result_slots.h"

#include <algorithm>

#include "comp/comp_program.h"

namespace pf {

ResultSlots assignResultSlots(const CompProgram& program) {
  const size_t resultCount = program.resultNames.size();
  const int never = static_cast<int>(program.steps.size());
  // The last step reading each result; a result nobody reads dies at its own step.
  std::vector<int> lastRead(resultCount, -1);
  for (size_t i = 0; i < program.steps.size(); ++i) {
    const CompiledStep& step = program.steps[i];
    lastRead[size_t(step.result)] = std::max(lastRead[size_t(step.result)], int(i));
    for (const CompiledValue& v : step.inputs)
      if (v.kind == CompiledValue::Kind::Result) lastRead[size_t(v.index)] = int(i);
  }
  if (program.output >= 0) lastRead[size_t(program.output)] = never;

  ResultSlots slots;
  slots.slotOf.assign(resultCount, -1);
  std::vector<int> free;  // slots whose result is dead, reused most recent first
  auto release = [&](int result, int step) {
    if (lastRead[size_t(result)] != step) return;
    lastRead[size_t(result)] = -1;  // once, however often the step reads it
    free.push_back(slots.slotOf[size_t(result)]);
  };
  for (size_t i = 0; i < program.steps.size(); ++i) {
    const CompiledStep& step = program.steps[i];
    // The step's own buffer is taken before its inputs' are given back: it never writes
    // into a buffer it reads.
    int slot;
    if (free.empty()) {
      slot = static_cast<int>(slots.slotChannels.size());
      slots.slotChannels.push_back(0);
    } else {
      slot = free.back();
      free.pop_back();
    }
    slots.slotOf[size_t(step.result)] = slot;
    const int channels = static_cast<int>(program.resultChannels[size_t(step.result)].size());
    slots.slotChannels[size_t(slot)] = std::max(slots.slotChannels[size_t(slot)], channels);
    for (const CompiledValue& v : step.inputs)
      if (v.kind == CompiledValue::Kind::Result) release(v.index, int(i));
    release(step.result, int(i));
  }
  return slots;
}

}  // namespace pf
