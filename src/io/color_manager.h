// OpenColorIO: the working space, input conversions and display/view output.
// Processors are built once per conversion and cached (thread-safe lookups).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/color.h"

namespace pf {

struct ColorSettings {
  std::string configPath;  // explicit config; else $OCIO; else the bundled config/passforge.ocio
  std::string sceneColorSpace;  // space of colors written in the scene; "" = working space
  std::string display;          // "" = the config's default display (sRGB)
  std::string view;             // "" = the display's default view (ACES SDR)

  // What comp, sheet and diff's reports take from the command line.
  static ColorSettings forDisplay(std::string config, std::string display, std::string view) {
    ColorSettings s;
    s.configPath = std::move(config);
    s.display = std::move(display);
    s.view = std::move(view);
    return s;
  }
};

// Applies one OCIO conversion to RGBA float pixels in place (alpha untouched).
class ColorConversion {
 public:
  virtual ~ColorConversion() = default;
  virtual void apply(float* rgba, size_t pixelCount) const = 0;
  virtual bool isNoOp() const = 0;
  Color apply(Color c) const {
    apply(&c.r, 1);
    return c;
  }
};

// Pixels that are display-referred already (a composed canvas, remapped data):
// quantizing them must not convert them again.
class NoColorConversion final : public ColorConversion {
 public:
  void apply(float*, size_t) const override {}
  bool isNoOp() const override { return true; }
};

// The config a ColorManager loads: settings.configPath, else $OCIO, else the bundled
// config (installed share/passforge/config next to the executable, else the source tree).
std::string resolveColorConfigPath(const ColorSettings& settings);

class ColorManager {
 public:
  // Throws InputError naming the config file (or the unknown space/display/view).
  static std::unique_ptr<ColorManager> load(const ColorSettings& settings);
  virtual ~ColorManager() = default;

  virtual const std::string& configPath() const = 0;
  virtual std::string workingSpace() const = 0;    // the scene_linear role, e.g. "ACEScg"
  virtual std::string colorInteropId() const = 0;  // of the working space, e.g. "lin_ap1_scene"
  virtual std::vector<std::string> colorSpaces() const = 0;
  virtual bool isDataSpace(const std::string& space) const = 0;  // Raw and other data spaces
  // The space the config's file rules give to `path` (e.g. sRGB - Texture for .jpg).
  virtual std::string colorSpaceForFile(const std::string& path) const = 0;

  // from -> working space. Throws InputError for an unknown space name.
  virtual std::shared_ptr<const ColorConversion> toWorking(const std::string& from) const = 0;
  virtual std::shared_ptr<const ColorConversion> between(const std::string& from,
                                                         const std::string& to) const = 0;
  // working space -> display/view ("" picks the defaults from the settings / config).
  virtual std::shared_ptr<const ColorConversion> displayView(const std::string& display,
                                                             const std::string& view) const = 0;
  // The settings' scene color space -> working space, for colors written in the scene.
  virtual Color sceneColorToWorking(const Color& c) const = 0;
};

}  // namespace pf
