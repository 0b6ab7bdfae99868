// How light groups name their passes: `<pass>_<group>` for every lighting row split by light
// group (passes/pass_registry.h, lightGroupPasses), so `specular_key.R` for group "key".
#pragma once

#include <cstddef>
#include <string>

namespace pf {

// The pass of light group `group` split from the lighting pass `pass`.
inline std::string lightGroupPassName(const std::string& pass, const std::string& group) {
  return pass + "_" + group;
}

// What a light group's longest channel name adds to the group's name: "specular_" before
// it and ".R" after (passes/pass_registry_test checks it against the passes). With it the
// group name is checked to fit an EXR channel name when the light is read.
inline constexpr size_t kLightGroupChannelExtraBytes = 11;

}  // namespace pf
