// Leaving out black lighting passes that were asked for only through a group.
#include "passes/black_passes.h"

#include <algorithm>

namespace pf {

std::vector<std::string> passesDroppableWhenBlack(const PassLayout& layout,
                                                  const std::vector<std::string>& requested) {
  std::vector<std::string> names;
  for (const PassDef& p : layout.passes()) {
    const bool lighting =
        p.passClass == PassClass::Lighting || p.passClass == PassClass::LightGroup;
    if (lighting && std::find(requested.begin(), requested.end(), p.name) == requested.end())
      names.push_back(p.name);
  }
  return names;
}

}  // namespace pf
