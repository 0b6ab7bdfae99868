// OpenColorIO: loads the config, builds and caches processors.
#include "io/color_manager.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <OpenColorIO/OpenColorIO.h>
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <utility>

#include "core/error.h"

namespace OCIO = OCIO_NAMESPACE;
namespace fs = std::filesystem;

namespace pf {

std::string resolveColorConfigPath(const ColorSettings& settings) {
  if (!settings.configPath.empty()) return settings.configPath;
  if (const char* env = std::getenv("OCIO"); env != nullptr && *env != '\0') return env;
  // An installed binary (prefix/bin/passforge) finds prefix/share/passforge/config.
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed =
        exe.parent_path() / ".." / "share" / "passforge" / "config" / "passforge.ocio";
    if (fs::exists(installed, ec)) return fs::weakly_canonical(installed, ec).string();
  }
  return PASSFORGE_SOURCE_DIR "/config/passforge.ocio";
}

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Color Interop Forum ids by the names and aliases the ACES configs use for each space.
struct InteropEntry {
  const char* id;
  std::vector<const char*> names;
};
const std::vector<InteropEntry>& interopTable() {
  static const std::vector<InteropEntry> table = {
      {"lin_ap0_scene", {"lin_ap0_scene", "ACES2065-1", "aces2065_1", "lin_ap0"}},
      {"lin_ap1_scene", {"lin_ap1_scene", "ACEScg", "lin_ap1"}},
      {"lin_rec709_scene",
       {"lin_rec709_scene", "Linear Rec.709 (sRGB)", "lin_rec709_srgb", "lin_rec709", "lin_srgb"}},
      {"srgb_rec709_scene", {"srgb_rec709_scene", "sRGB - Texture", "srgb_tx", "srgb_texture"}},
      {"lin_p3d65_scene", {"lin_p3d65_scene", "Linear P3-D65", "lin_p3d65"}},
      {"lin_rec2020_scene", {"lin_rec2020_scene", "Linear Rec.2020", "lin_rec2020"}},
  };
  return table;
}

class OcioConversion final : public ColorConversion {
 public:
  explicit OcioConversion(const OCIO::ConstProcessorRcPtr& processor)
      : cpu_(processor->getDefaultCPUProcessor()), noOp_(processor->isNoOp()) {}

  using ColorConversion::apply;
  void apply(float* rgba, size_t pixelCount) const override {
    if (noOp_ || pixelCount == 0) return;
    OCIO::PackedImageDesc desc(rgba, static_cast<long>(pixelCount), 1, 4);
    cpu_->apply(desc);
  }
  bool isNoOp() const override { return noOp_; }

 private:
  OCIO::ConstCPUProcessorRcPtr cpu_;
  bool noOp_;
};

class OcioColorManager final : public ColorManager {
 public:
  explicit OcioColorManager(const ColorSettings& settings)
      : settings_(settings), path_(resolveColorConfigPath(settings)) {
    std::error_code ec;
    if (!fs::is_regular_file(path_, ec)) {
      throw InputError(fmt::format("color config '{}' does not exist{}", path_, origin()));
    }
    try {
      config_ = OCIO::Config::CreateFromFile(path_.c_str());
      config_->validate();
    } catch (const OCIO::Exception& e) {
      throw InputError(fmt::format("color config '{}'{}: {}", path_, origin(), e.what()));
    }
    if (!config_->hasRole(OCIO::ROLE_SCENE_LINEAR)) {
      throw InputError(fmt::format("color config '{}' has no scene_linear role", path_));
    }
    working_ = config_->getColorSpace(OCIO::ROLE_SCENE_LINEAR)->getName();
    // Fail at load, not mid-render, on names the settings got wrong.
    if (!settings_.sceneColorSpace.empty()) {
      settings_.sceneColorSpace = canonicalSpace(settings_.sceneColorSpace);
    }
    const std::string display = resolveDisplay("");
    resolveView(display, "");
  }

  const std::string& configPath() const override { return path_; }
  std::string workingSpace() const override { return working_; }

  std::string colorInteropId() const override {
    std::vector<std::string> names = {working_};
    const auto cs = config_->getColorSpace(working_.c_str());
    for (size_t i = 0; i < cs->getNumAliases(); ++i) names.emplace_back(cs->getAlias(i));
    for (const InteropEntry& entry : interopTable()) {
      for (const char* known : entry.names) {
        for (const std::string& name : names) {
          if (lower(name) == lower(known)) return entry.id;
        }
      }
    }
    return working_;
  }

  std::vector<std::string> colorSpaces() const override {
    std::vector<std::string> names;
    const int n =
        config_->getNumColorSpaces(OCIO::SEARCH_REFERENCE_SPACE_ALL, OCIO::COLORSPACE_ALL);
    for (int i = 0; i < n; ++i) {
      names.emplace_back(config_->getColorSpaceNameByIndex(OCIO::SEARCH_REFERENCE_SPACE_ALL,
                                                           OCIO::COLORSPACE_ALL, i));
    }
    return names;
  }

  bool isDataSpace(const std::string& space) const override {
    return config_->getColorSpace(canonicalSpace(space).c_str())->isData();
  }

  std::string colorSpaceForFile(const std::string& path) const override {
    const std::string space = config_->getColorSpaceFromFilepath(path.c_str());
    // Rules may name a role (the Default rule names "default") or an alias.
    const auto cs = config_->getColorSpace(space.c_str());
    return cs ? cs->getName() : space;
  }

  std::shared_ptr<const ColorConversion> toWorking(const std::string& from) const override {
    return between(from, working_);
  }

  std::shared_ptr<const ColorConversion> between(const std::string& from,
                                                 const std::string& to) const override {
    const std::pair<std::string, std::string> key{canonicalSpace(from), canonicalSpace(to)};
    std::lock_guard lock(mutex_);
    auto& slot = spaceCache_[key];
    if (!slot) {
      slot = build([&] { return config_->getProcessor(key.first.c_str(), key.second.c_str()); },
                   fmt::format("'{}' to '{}'", key.first, key.second));
    }
    return slot;
  }

  std::shared_ptr<const ColorConversion> displayView(const std::string& display,
                                                     const std::string& view) const override {
    const std::string d = resolveDisplay(display);
    const std::pair<std::string, std::string> key{d, resolveView(d, view)};
    std::lock_guard lock(mutex_);
    auto& slot = viewCache_[key];
    if (!slot) {
      slot = build(
          [&] {
            auto transform = OCIO::DisplayViewTransform::Create();
            transform->setSrc(working_.c_str());
            transform->setDisplay(key.first.c_str());
            transform->setView(key.second.c_str());
            return config_->getProcessor(transform);
          },
          fmt::format("display '{}' view '{}'", key.first, key.second));
    }
    return slot;
  }

  Color sceneColorToWorking(const Color& c) const override {
    if (settings_.sceneColorSpace.empty() || settings_.sceneColorSpace == working_) return c;
    return toWorking(settings_.sceneColorSpace)->apply(c);
  }

 private:
  std::string origin() const {
    if (!settings_.configPath.empty()) return "";
    const char* env = std::getenv("OCIO");
    return (env != nullptr && *env != '\0') ? " (from $OCIO)" : " (the bundled config)";
  }

  std::shared_ptr<const ColorConversion> build(
      const std::function<OCIO::ConstProcessorRcPtr()>& make, const std::string& what) const {
    try {
      return std::make_shared<OcioConversion>(make());
    } catch (const OCIO::Exception& e) {
      throw InputError(
          fmt::format("color config '{}': cannot convert {}: {}", path_, what, e.what()));
    }
  }

  // Resolves roles and aliases to the space's name; unknown names list the valid ones.
  std::string canonicalSpace(const std::string& name) const {
    const auto cs = config_->getColorSpace(name.c_str());
    if (!cs) {
      throw InputError(fmt::format("unknown color space '{}' in color config '{}'; valid: {}", name,
                                   path_, fmt::join(colorSpaces(), ", ")));
    }
    return cs->getName();
  }

  std::string resolveDisplay(const std::string& display) const {
    const std::string d = !display.empty()             ? display
                          : !settings_.display.empty() ? settings_.display
                                                       : config_->getDefaultDisplay();
    std::vector<std::string> displays;
    for (int i = 0; i < config_->getNumDisplays(); ++i) {
      displays.emplace_back(config_->getDisplay(i));
    }
    if (std::find(displays.begin(), displays.end(), d) == displays.end()) {
      throw InputError(fmt::format("unknown display '{}' in color config '{}'; valid: {}", d, path_,
                                   fmt::join(displays, ", ")));
    }
    return d;
  }

  std::string resolveView(const std::string& display, const std::string& view) const {
    const std::string v = !view.empty()             ? view
                          : !settings_.view.empty() ? settings_.view
                                                    : config_->getDefaultView(display.c_str());
    std::vector<std::string> views;
    for (int i = 0; i < config_->getNumViews(display.c_str()); ++i) {
      views.emplace_back(config_->getView(display.c_str(), i));
    }
    if (std::find(views.begin(), views.end(), v) == views.end()) {
      throw InputError(
          fmt::format("unknown view '{}' for display '{}' in color config '{}'; "
                      "valid: {}",
                      v, display, path_, fmt::join(views, ", ")));
    }
    return v;
  }

  ColorSettings settings_;
  std::string path_;
  OCIO::ConstConfigRcPtr config_;
  std::string working_;

  using Key = std::pair<std::string, std::string>;
  mutable std::mutex mutex_;
  mutable std::map<Key, std::shared_ptr<const ColorConversion>> spaceCache_;  // (from, to)
  mutable std::map<Key, std::shared_ptr<const ColorConversion>> viewCache_;   // (display, view)
};

}  // namespace

std::unique_ptr<ColorManager> ColorManager::load(const ColorSettings& settings) {
  return std::make_unique<OcioColorManager>(settings);
}

}  // namespace pf
