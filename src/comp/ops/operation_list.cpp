// The explicit list of compositing operations, in the order docs/compositing.md shows them.
// Adding an operation: its file in comp/ops/ (kernel, parse and compile, and the
// CompOperation row with its keys and docs; src/comp/CMakeLists.txt globs comp/ops/), its
// two lines here; then regenerate docs/compositing.md's table
// (passforge operations --markdown), which a test keeps current.
#include "comp/comp_operation.h"

namespace pf {

const CompOperation& plusOperation();
const CompOperation& multiplyOperation();
const CompOperation& subtractOperation();
const CompOperation& divideOperation();
const CompOperation& multiplyAddOperation();
const CompOperation& exposureOperation();
const CompOperation& gainOperation();
const CompOperation& remixOperation();
const CompOperation& aoOperation();
const CompOperation& overOperation();
const CompOperation& copyAlphaOperation();
const CompOperation& shuffleOperation();

const std::vector<const CompOperation*>& compOperations() {
  static const std::vector<const CompOperation*> list({
      &plusOperation(),
      &multiplyOperation(),
      &subtractOperation(),
      &divideOperation(),
      &multiplyAddOperation(),
      &exposureOperation(),
      &gainOperation(),
      &remixOperation(),
      &aoOperation(),
      &overOperation(),
      &copyAlphaOperation(),
      &shuffleOperation(),
  });
  return list;
}

const CompOperation* findCompOperation(const std::string& name) {
  for (const CompOperation* op : compOperations())
    if (name == op->name) return op;
  return nullptr;
}

}  // namespace pf
