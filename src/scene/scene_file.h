// A scene file, read once: its JSON with the `--set` overrides applied and its keyframed
// values found and checked. Each frame of a shot is then parsed from it into plain data
// (SceneDesc), without reading the file again.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/json_source.h"
#include "scene/scene_animation.h"
#include "scene/scene_desc.h"
#include "shading/light_type.h"
#include "shading/shader.h"

namespace pf {

class SceneFile {
 public:
  // Throws InputError for bad JSON, overrides or keys, and for values that are bad at the
  // still frame or at any key's frame (the message names the frame).
  SceneFile(std::string text, std::string fileName, std::string directory,
            const std::vector<std::string>& overrides, const ShaderRegistry& shaders,
            const LightRegistry& lights);
  static SceneFile load(const std::string& path, const std::vector<std::string>& overrides,
                        const ShaderRegistry& shaders, const LightRegistry& lights);

  bool animated() const { return !animation_.empty(); }
  const SceneAnimation& animation() const { return animation_; }
  // The options, which are the same at every frame.
  const OptionsDesc& options() const { return options_; }
  // The frame of a still render: options.frames.start.
  int stillFrame() const { return options_.frames.start; }
  // The scene at `frame` (any real frame: motion blur evaluates between frames). Values
  // out of range there throw InputError naming the frame.
  SceneDesc at(double frame) const;
  // What reading the file found doubtful but accepted (a glTF camera's absurd aspect ratio),
  // each located in the file: for the command to print.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  SceneDesc parse(double frame) const;

  std::unique_ptr<JsonSource> source_;
  std::string directory_;
  const ShaderRegistry* shaders_;
  const LightRegistry* lights_;
  SceneAnimation animation_;
  OptionsDesc options_;
  SceneDesc still_;  // parsed once: a still scene is never parsed again
  std::vector<std::string> warnings_;
};

}  // namespace pf
