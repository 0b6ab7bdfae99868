// The bundled OCIO config, ColorManager conversions and the display-image / preview output.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <OpenColorIO/OpenColorIO.h>
#include <OpenImageIO/imageio.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <thread>

#include "core/error.h"
#include "io/color_manager.h"
#include "io/display_image.h"
#include "io/preview_writer.h"
#include "support/temp_dir.h"

namespace OCIO = OCIO_NAMESPACE;
namespace fs = std::filesystem;

namespace pf {
namespace {

const std::string kBundled = PASSFORGE_SOURCE_DIR "/config/passforge.ocio";
const std::string kUntoneMapped = "Un-tone-mapped";
const std::string kAcesSdr = "ACES 1.0 - SDR Video";
const std::string kSrgbDisplay = "sRGB - Display";
const std::string kRec1886Display = "Rec.1886 Rec.709 - Display";

float srgbOetf(float v) {
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.f / 2.4f) - 0.055f;
}

// Sets or unsets an environment variable for one test, restoring it afterwards.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::optional<std::string>& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) {
      setenv(name, value->c_str(), 1);
    } else {
      unsetenv(name);
    }
  }
  ~ScopedEnv() {
    if (old_) {
      setenv(name_.c_str(), old_->c_str(), 1);
    } else {
      unsetenv(name_.c_str());
    }
  }

 private:
  std::string name_;
  std::optional<std::string> old_;
};

using test::TempDir;

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A copy of the bundled config with one text substitution (e.g. another scene_linear).
std::string writeVariant(const TempDir& dir, const std::string& name, const std::regex& from,
                         const std::string& to) {
  const std::string text = std::regex_replace(readText(kBundled), from, to);
  const std::string path = dir.file(name);
  std::ofstream(path) << text;
  return path;
}

std::string withSceneLinear(const TempDir& dir, const std::string& space) {
  return writeVariant(dir, "scene-linear.ocio", std::regex("scene_linear: ACEScg"),
                      "scene_linear: " + space);
}

std::unique_ptr<ColorManager> bundled(ColorSettings settings = {}) {
  settings.configPath = kBundled;
  return ColorManager::load(settings);
}

std::unique_ptr<ColorManager> loadConfig(const std::string& path) {
  ColorSettings settings;
  settings.configPath = path;
  return ColorManager::load(settings);
}

ColorSettings withScene(const std::string& sceneColorSpace) {
  ColorSettings settings;
  settings.sceneColorSpace = sceneColorSpace;
  return settings;
}

ColorSettings withView(const std::string& display, const std::string& view) {
  ColorSettings settings;
  settings.display = display;
  settings.view = view;
  return settings;
}

QuantizeOptions quantizeOptions(int bits, bool dither = false, bool keepAlpha = false) {
  QuantizeOptions options;
  options.bits = bits;
  options.dither = dither;
  options.keepAlpha = keepAlpha;
  return options;
}

std::string inputErrorMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

void expectColorNear(const Color& c, float r, float g, float b, float tolerance) {
  EXPECT_NEAR(c.r, r, tolerance);
  EXPECT_NEAR(c.g, g, tolerance);
  EXPECT_NEAR(c.b, b, tolerance);
}

// ---- the bundled config itself -------------------------------------------------------

TEST(ColorConfig, BundledConfigLoadsAndValidates) {
  OCIO::ConstConfigRcPtr config;
  ASSERT_NO_THROW(config = OCIO::Config::CreateFromFile(kBundled.c_str()));
  EXPECT_NO_THROW(config->validate());
  EXPECT_EQ(config->getMajorVersion(), 2u);
  EXPECT_EQ(config->getMinorVersion(), 1u);
  for (const char* name :
       {"ACES2065-1", "ACEScg", "ACEScct", "Linear Rec.709 (sRGB)", "sRGB - Texture", "Raw",
        "CIE-XYZ-D65", "sRGB - Display", "Rec.1886 Rec.709 - Display"}) {
    EXPECT_TRUE(config->getColorSpace(name)) << name;
  }
  for (const char* name : {"CIE-XYZ-D65", "sRGB - Display", "Rec.1886 Rec.709 - Display"}) {
    EXPECT_EQ(config->getColorSpace(name)->getReferenceSpaceType(), OCIO::REFERENCE_SPACE_DISPLAY)
        << name;
  }
}

TEST(ColorConfig, Roles) {
  const auto config = OCIO::Config::CreateFromFile(kBundled.c_str());
  auto role = [&](const char* r) -> std::string {
    const auto cs = config->getColorSpace(r);
    return cs ? cs->getName() : "<undefined>";
  };
  EXPECT_EQ(role(OCIO::ROLE_SCENE_LINEAR), "ACEScg");
  EXPECT_EQ(role(OCIO::ROLE_RENDERING), "ACEScg");
  EXPECT_EQ(role(OCIO::ROLE_DATA), "Raw");
  EXPECT_TRUE(config->getColorSpace(OCIO::ROLE_DATA)->isData());
  EXPECT_EQ(role(OCIO::ROLE_DEFAULT), "sRGB - Texture");
  EXPECT_EQ(role(OCIO::ROLE_COLOR_PICKING), "sRGB - Texture");
  EXPECT_EQ(role(OCIO::ROLE_TEXTURE_PAINT), "sRGB - Texture");
  EXPECT_EQ(role(OCIO::ROLE_MATTE_PAINT), "ACEScct");
  EXPECT_EQ(role(OCIO::ROLE_COLOR_TIMING), "ACEScct");
  EXPECT_EQ(role(OCIO::ROLE_COMPOSITING_LOG), "ACEScct");
  EXPECT_EQ(role(OCIO::ROLE_INTERCHANGE_SCENE), "ACES2065-1");
  EXPECT_EQ(role(OCIO::ROLE_INTERCHANGE_DISPLAY), "CIE-XYZ-D65");
}

TEST(ColorConfig, DisplaysAndViews) {
  const auto config = OCIO::Config::CreateFromFile(kBundled.c_str());
  ASSERT_EQ(config->getNumDisplays(), 2);
  EXPECT_EQ(std::string(config->getDisplay(0)), kSrgbDisplay);
  EXPECT_EQ(std::string(config->getDisplay(1)), kRec1886Display);
  EXPECT_EQ(std::string(config->getDefaultDisplay()), kSrgbDisplay);
  for (const std::string& display : {kSrgbDisplay, kRec1886Display}) {
    ASSERT_EQ(config->getNumViews(display.c_str()), 3) << display;
    EXPECT_EQ(config->getView(display.c_str(), 0), kAcesSdr);
    EXPECT_EQ(config->getView(display.c_str(), 1), kUntoneMapped);
    EXPECT_EQ(std::string(config->getView(display.c_str(), 2)), "Raw");
    EXPECT_EQ(config->getDefaultView(display.c_str()), kAcesSdr);
  }
}

// ---- loading -----------------------------------------------------------------------------

TEST(ColorManager, LoadsTheBundledConfigByDefault) {
  ScopedEnv noOcio("OCIO", std::nullopt);
  const auto cm = ColorManager::load({});
  EXPECT_TRUE(fs::equivalent(cm->configPath(), kBundled)) << cm->configPath();
  EXPECT_EQ(cm->workingSpace(), "ACEScg");
}

TEST(ColorManager, OcioEnvironmentOverridesTheBundledConfig) {
  TempDir dir;
  const std::string alt = withSceneLinear(dir, "Linear Rec.709 (sRGB)");
  ScopedEnv ocio("OCIO", alt);
  const auto cm = ColorManager::load({});
  EXPECT_EQ(cm->configPath(), alt);
  EXPECT_EQ(cm->workingSpace(), "Linear Rec.709 (sRGB)");
  // An explicit config beats $OCIO.
  EXPECT_EQ(bundled()->workingSpace(), "ACEScg");
}

TEST(ColorManager, EmptyOcioEnvironmentIsIgnored) {
  ScopedEnv ocio("OCIO", std::string());
  EXPECT_TRUE(fs::equivalent(ColorManager::load({})->configPath(), kBundled));
}

TEST(ColorManager, MissingConfigNamesThePath) {
  const std::string path = "/nonexistent/dir/studio.ocio";
  const std::string message = inputErrorMessage([&] { loadConfig(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
}

TEST(ColorManager, MissingOcioEnvironmentConfigNamesPathAndOrigin) {
  ScopedEnv ocio("OCIO", std::string("/nonexistent/env.ocio"));
  const std::string message = inputErrorMessage([] { ColorManager::load({}); });
  EXPECT_NE(message.find("/nonexistent/env.ocio"), std::string::npos) << message;
  EXPECT_NE(message.find("$OCIO"), std::string::npos) << message;
}

TEST(ColorManager, MalformedConfigNamesThePath) {
  TempDir dir;
  const std::string path = dir.file("broken.ocio");
  std::ofstream(path) << "ocio_profile_version: 2.1\nroles: [this is: not a map\n";
  const std::string message = inputErrorMessage([&] { loadConfig(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
}

TEST(ColorManager, InvalidSettingsFailAtLoad) {
  EXPECT_NE(inputErrorMessage([] { bundled(withScene("Nope Space")); }).find("Nope Space"),
            std::string::npos);
  EXPECT_NE(inputErrorMessage([] { bundled(withView("Nope Display", "")); }).find(kSrgbDisplay),
            std::string::npos);
  EXPECT_NE(inputErrorMessage([] { bundled(withView("", "Nope View")); }).find(kUntoneMapped),
            std::string::npos);
}

// ---- names, ids and file rules ----------------------------------------------------------------

TEST(ColorManager, WorkingSpaceAndInteropId) {
  const auto cm = bundled();
  EXPECT_EQ(cm->workingSpace(), "ACEScg");
  EXPECT_EQ(cm->colorInteropId(), "lin_ap1_scene");

  TempDir dir;
  auto interopFor = [&](const std::string& sceneLinear) {
    return loadConfig(withSceneLinear(dir, sceneLinear))->colorInteropId();
  };
  EXPECT_EQ(interopFor("Linear Rec.709 (sRGB)"), "lin_rec709_scene");
  EXPECT_EQ(interopFor("ACES2065-1"), "lin_ap0_scene");
  EXPECT_EQ(interopFor("sRGB - Texture"), "srgb_rec709_scene");
  EXPECT_EQ(interopFor("ACEScct"), "ACEScct");  // no interop id: the space name

  // A config without our aliases still maps the well-known names.
  const std::string noAliases =
      writeVariant(dir, "no-aliases.ocio", std::regex("\n *aliases: \\[[^\\]]*\\]"), "");
  EXPECT_EQ(readText(noAliases).find("aliases: ["), std::string::npos);
  EXPECT_EQ(loadConfig(noAliases)->colorInteropId(), "lin_ap1_scene");
}

TEST(ColorManager, ListsColorSpaces) {
  const auto spaces = bundled()->colorSpaces();
  for (const char* name : {"ACES2065-1", "ACEScg", "Linear Rec.709 (sRGB)", "sRGB - Texture", "Raw",
                           "sRGB - Display", "Rec.1886 Rec.709 - Display"}) {
    EXPECT_NE(std::find(spaces.begin(), spaces.end(), name), spaces.end()) << name;
  }
}

TEST(ColorManager, FileRules) {
  const auto cm = bundled();
  EXPECT_EQ(cm->colorSpaceForFile(PASSFORGE_SHARED_DIR "/textures/wood-table.jpg"),
            "sRGB - Texture");
  EXPECT_EQ(cm->colorSpaceForFile("PAINT.JPG"), "sRGB - Texture");
  EXPECT_EQ(cm->colorSpaceForFile("a.jpeg"), "sRGB - Texture");
  EXPECT_EQ(cm->colorSpaceForFile("dir/mask.png"), "sRGB - Texture");
  EXPECT_EQ(cm->colorSpaceForFile("scan.tif"), "sRGB - Texture");
  EXPECT_EQ(cm->colorSpaceForFile(PASSFORGE_SHARED_DIR "/envmaps/studio.exr"),
            "Linear Rec.709 (sRGB)");
  EXPECT_EQ(cm->colorSpaceForFile("sky.HDR"), "Linear Rec.709 (sRGB)");
  // The Default rule names the default role; the manager returns the space behind it.
  EXPECT_EQ(cm->colorSpaceForFile("texture.unknown"), "sRGB - Texture");
}

TEST(ColorManager, DataSpaces) {
  const auto cm = bundled();
  EXPECT_TRUE(cm->isDataSpace("Raw"));
  EXPECT_TRUE(cm->isDataSpace("data"));  // the role
  EXPECT_FALSE(cm->isDataSpace("ACEScg"));
  EXPECT_FALSE(cm->isDataSpace("sRGB - Texture"));
  const auto raw = cm->toWorking("Raw");
  EXPECT_TRUE(raw->isNoOp());
  const Color c = raw->apply(Color(0.5f, -2.f, 7.f, 0.25f));
  EXPECT_EQ(c.r, 0.5f);
  EXPECT_EQ(c.g, -2.f);
  EXPECT_EQ(c.b, 7.f);
  EXPECT_EQ(c.a, 0.25f);
}

TEST(ColorManager, UnknownNamesListTheValidOnes) {
  const auto cm = bundled();
  const std::string space = inputErrorMessage([&] { cm->between("ACEScg", "Nope Space"); });
  for (const char* expected : {"Nope Space", "ACEScg", "sRGB - Texture", "Raw", "passforge.ocio"}) {
    EXPECT_NE(space.find(expected), std::string::npos) << expected << " in: " << space;
  }
  EXPECT_NE(inputErrorMessage([&] { cm->toWorking("Nope"); }).find("Linear Rec.709 (sRGB)"),
            std::string::npos);
  EXPECT_NE(inputErrorMessage([&] { cm->isDataSpace("Nope"); }).find("Raw"), std::string::npos);
  const std::string display = inputErrorMessage([&] { cm->displayView("Nope Display", ""); });
  EXPECT_NE(display.find("Nope Display"), std::string::npos) << display;
  EXPECT_NE(display.find(kRec1886Display), std::string::npos) << display;
  const std::string view = inputErrorMessage([&] { cm->displayView(kSrgbDisplay, "Nope View"); });
  EXPECT_NE(view.find("Nope View"), std::string::npos) << view;
  EXPECT_NE(view.find(kAcesSdr), std::string::npos) << view;
  EXPECT_NE(view.find(kUntoneMapped), std::string::npos) << view;
}

// ---- conversions
// ---------------------------------------------------------------------------------

TEST(ColorManager, SrgbTextureHalfIsLinearGray) {
  const auto cm = bundled();
  const Color lin =
      cm->between("sRGB - Texture", "Linear Rec.709 (sRGB)")->apply(Color::gray(0.5f));
  expectColorNear(lin, 0.214041f, 0.214041f, 0.214041f, 1e-4f);
  // A neutral stays neutral in ACEScg; alpha is not converted.
  const Color cg = cm->toWorking("sRGB - Texture")->apply(Color::gray(0.5f, 0.3f));
  expectColorNear(cg, 0.214041f, 0.214041f, 0.214041f, 1e-4f);
  EXPECT_EQ(cg.a, 0.3f);
}

TEST(ColorManager, Rec709RedInAcescg) {
  const Color c = bundled()->between("Linear Rec.709 (sRGB)", "ACEScg")->apply(Color(1, 0, 0));
  expectColorNear(c, 0.6131f, 0.0702f, 0.0206f, 1e-3f);
}

TEST(ColorManager, RoundTripThroughAces2065) {
  const auto cm = bundled();
  const Color in(0.3f, 0.6f, 0.1f);
  const Color out =
      cm->between("ACES2065-1", "ACEScg")->apply(cm->between("ACEScg", "ACES2065-1")->apply(in));
  expectColorNear(out, in.r, in.g, in.b, 1e-5f);
}

TEST(ColorManager, UntoneMappedViewIsTheSrgbCurve) {
  const auto cm = bundled();
  const Color c = cm->displayView(kSrgbDisplay, kUntoneMapped)->apply(Color::gray(0.18f, 0.5f));
  expectColorNear(c, srgbOetf(0.18f), srgbOetf(0.18f), srgbOetf(0.18f), 1e-4f);
  EXPECT_NEAR(c.r, 0.4613f, 1e-4f);
  EXPECT_EQ(c.a, 0.5f);
  // Rec.1886 is a pure 2.4 gamma.
  const Color v = cm->displayView(kRec1886Display, kUntoneMapped)->apply(Color::gray(0.18f));
  EXPECT_NEAR(v.g, std::pow(0.18f, 1.f / 2.4f), 1e-4f);
}

TEST(ColorManager, AcesSdrViewToneMaps) {
  const auto cm = bundled();
  for (const std::string& display : {kSrgbDisplay, kRec1886Display}) {
    const auto view = cm->displayView(display, kAcesSdr);
    const Color mid = view->apply(Color::gray(0.18f));
    EXPECT_GT(mid.g, 0.3f) << display;
    EXPECT_LT(mid.g, 0.5f) << display;
    EXPECT_NEAR(mid.r, mid.b, 1e-4f) << display;  // neutral in, neutral out
    float previous = mid.g;
    for (float v : {1.f, 10.f, 100.f, 1e4f}) {
      const float out = view->apply(Color::gray(v)).g;
      EXPECT_GT(out, previous - 1e-6f) << display << " at " << v;
      EXPECT_LT(out, 1.0001f) << display << " at " << v;
      previous = out;
    }
    EXPECT_GT(previous, 0.99f) << display;  // very bright goes to display white
  }
}

TEST(ColorManager, DefaultsPickTheConfigsDisplayAndView) {
  const auto cm = bundled();
  EXPECT_EQ(cm->displayView("", ""), cm->displayView(kSrgbDisplay, kAcesSdr));
  EXPECT_EQ(cm->displayView(kRec1886Display, ""), cm->displayView(kRec1886Display, kAcesSdr));
  // The settings' display/view replace the config's defaults.
  const auto custom = bundled(withView(kRec1886Display, kUntoneMapped));
  EXPECT_EQ(custom->displayView("", ""), custom->displayView(kRec1886Display, kUntoneMapped));
}

TEST(ColorManager, ProcessorsAreBuiltOncePerPair) {
  const auto cm = bundled();
  const auto first = cm->toWorking("sRGB - Texture");
  EXPECT_EQ(first, cm->between("sRGB - Texture", "ACEScg"));
  EXPECT_EQ(first, cm->between("srgb_tx", "scene_linear"));  // alias and role: same pair
  EXPECT_NE(first, cm->between("sRGB - Texture", "Linear Rec.709 (sRGB)"));

  std::vector<std::shared_ptr<const ColorConversion>> seen(8);
  std::vector<std::thread> threads;
  for (size_t i = 0; i < seen.size(); ++i) {
    threads.emplace_back([&, i] { seen[i] = cm->displayView(kSrgbDisplay, kUntoneMapped); });
  }
  for (auto& t : threads) t.join();
  for (const auto& s : seen) EXPECT_EQ(s, seen[0]);
}

TEST(ColorManager, SceneColorsConvertFromTheSceneSpace) {
  const Color red(1, 0, 0, 1);
  expectColorNear(bundled()->sceneColorToWorking(red), 1, 0, 0, 0);
  const auto cm = bundled(withScene("lin_rec709"));  // an alias works too
  const Color c = cm->sceneColorToWorking(red);
  expectColorNear(c, 0.6131f, 0.0702f, 0.0206f, 1e-3f);
  EXPECT_EQ(c.a, 1.f);
}

// ---- display images and the preview -------------------------------------------------------------

struct ReadImage {
  int width = 0, height = 0, channels = 0;
  std::vector<uint16_t> values;
};

ReadImage readBack(const std::string& path, OIIO::TypeDesc type = OIIO::TypeDesc::UINT8) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // the stored values, not premultiplied
  auto in = OIIO::ImageInput::open(path, &config);
  EXPECT_TRUE(in) << path << ": " << OIIO::geterror();
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  ReadImage r{spec.width, spec.height, spec.nchannels, {}};
  const size_t n = static_cast<size_t>(r.width) * r.height * r.channels;
  if (type == OIIO::TypeDesc::UINT8) {
    std::vector<uint8_t> bytes(n);
    EXPECT_TRUE(in->read_image(0, 0, 0, r.channels, OIIO::TypeDesc::UINT8, bytes.data()));
    r.values.assign(bytes.begin(), bytes.end());
  } else {
    r.values.resize(n);
    EXPECT_TRUE(in->read_image(0, 0, 0, r.channels, OIIO::TypeDesc::UINT16, r.values.data()));
  }
  return r;
}

// A 3x2 region at (2,1) of an 8x6 render; a diffuse layer first so beauty must be looked up.
RenderImage regionImage(const std::vector<Color>& beautyPixels) {
  RenderImage image;
  image.displayWindow = Box2i::fromOriginSize(0, 0, 8, 6);
  image.dataWindow = Box2i::fromOriginSize(2, 1, 3, 2);
  ImageLayer diffuse{"diffuse", {"R", "G", "B"}, PixelType::Float, PassClass::Lighting, {}};
  diffuse.pixels.assign(6 * 3, 0.9f);
  ImageLayer beauty{"beauty", {"R", "G", "B", "A"}, PixelType::Half, PassClass::Beauty, {}};
  for (const Color& c : beautyPixels)
    beauty.pixels.insert(beauty.pixels.end(), {c.r, c.g, c.b, c.a});
  image.layers = {diffuse, beauty};
  return image;
}

TEST(Preview, PngHoldsTheQuantizedDisplayValuesOfTheDataWindow) {
  TempDir dir;
  const std::string path = dir.file("preview.png");
  const auto cm = bundled();
  // 0.18 -> sRGB 0.4614 -> 117.6; values above 1 and below 0 clamp; ACEScg red leaves the
  // Rec.709 gamut (G, B < 0) and clamps to pure red.
  writePreview(path,
               regionImage({Color::gray(0.18f), Color::gray(1.f), Color::gray(0.f),
                            Color::gray(4.f), Color::gray(-0.5f), Color(1, 0, 0)}),
               *cm, kSrgbDisplay, kUntoneMapped);
  const ReadImage r = readBack(path);
  ASSERT_EQ(r.width, 3);
  ASSERT_EQ(r.height, 2);
  ASSERT_EQ(r.channels, 3);
  const std::vector<uint16_t> expected = {118, 118, 118, 255, 255, 255, 0,   0, 0,
                                          255, 255, 255, 0,   0,   0,   255, 0, 0};
  EXPECT_EQ(r.values, expected);
  // Written atomically: nothing but the preview is left in the directory.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

TEST(Preview, DefaultViewIsTheAcesSdrTransform) {
  TempDir dir;
  const std::string path = dir.file("aces.png");
  const auto cm = bundled();
  const float expected = cm->displayView(kSrgbDisplay, kAcesSdr)->apply(Color::gray(0.18f)).g;
  writePreview(path, regionImage(std::vector<Color>(6, Color::gray(0.18f))), *cm, "", "");
  const ReadImage r = readBack(path);
  ASSERT_EQ(r.values.size(), 18u);
  EXPECT_EQ(r.values[0], static_cast<uint16_t>(std::lround(expected * 255.f)));
  EXPECT_EQ(r.values[0], 91);  // ACES SDR puts 18% gray at about 0.356
}

TEST(Preview, SixteenBitPngAndKeptAlpha) {
  TempDir dir;
  const std::string path = dir.file("deep.png");
  const auto cm = bundled();
  writePreview(path,
               regionImage({Color::gray(1.f, 0.5f), Color::gray(0.05f, 2.f), Color::gray(0.f),
                            Color::gray(0.f), Color::gray(0.f), Color::gray(0.f)}),
               *cm, kSrgbDisplay, kUntoneMapped, quantizeOptions(16, false, true));
  const ReadImage r = readBack(path, OIIO::TypeDesc::UINT16);
  ASSERT_EQ(r.channels, 4);
  ASSERT_EQ(r.values.size(), 24u);
  EXPECT_EQ(r.values[0], 65535);
  EXPECT_NEAR(r.values[3], 32768, 1);  // alpha 0.5, not converted
  EXPECT_NEAR(r.values[4], srgbOetf(0.05f) * 65535.f, 1.5f);
  EXPECT_EQ(r.values[7], 65535);  // alpha 2 clamps
}

TEST(Preview, JpegIsWritten) {
  TempDir dir;
  const std::string path = dir.file("preview.JPG");
  writePreview(path, regionImage(std::vector<Color>(6, Color::gray(0.18f))), *bundled(),
               kSrgbDisplay, kUntoneMapped);
  const ReadImage r = readBack(path);
  ASSERT_EQ(r.width, 3);
  ASSERT_EQ(r.channels, 3);
  for (uint16_t v : r.values) EXPECT_NEAR(v, 118, 2);
}

TEST(Preview, OverwritesAnExistingFile) {
  TempDir dir;
  const std::string path = dir.file("again.png");
  const auto cm = bundled();
  writePreview(path, regionImage(std::vector<Color>(6, Color::gray(1.f))), *cm, kSrgbDisplay,
               kUntoneMapped);
  writePreview(path, regionImage(std::vector<Color>(6, Color::gray(0.f))), *cm, kSrgbDisplay,
               kUntoneMapped);
  EXPECT_EQ(readBack(path).values, std::vector<uint16_t>(18, 0));
}

TEST(Preview, BadRequestsAreInputErrors) {
  TempDir dir;
  const auto cm = bundled();
  const RenderImage image = regionImage(std::vector<Color>(6, Color::gray(0.5f)));
  for (const char* name : {"preview.exr", "preview.bmp", "preview"}) {
    const std::string path = dir.file(name);
    EXPECT_NE(inputErrorMessage([&] { writePreview(path, image, *cm, "", ""); }).find(path),
              std::string::npos);
  }
  EXPECT_THROW(writePreview(dir.file("deep.jpg"), image, *cm, "", "", quantizeOptions(16)),
               InputError);
  EXPECT_THROW(writePreview(dir.file("odd.png"), image, *cm, "", "", quantizeOptions(12)),
               InputError);
  RenderImage noBeauty = image;
  noBeauty.layers.pop_back();
  EXPECT_THROW(writePreview(dir.file("none.png"), noBeauty, *cm, "", ""), InputError);
  EXPECT_THROW(writePreview(dir.file("view.png"), image, *cm, "", "Nope"), InputError);
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(DisplayImage, OrderedDitherIsDeterministicAndKeepsTheAverage) {
  const auto cm = bundled();
  const auto raw = cm->displayView(kSrgbDisplay, "Raw");  // no conversion: quantizing only
  ASSERT_TRUE(raw->isNoOp());
  std::vector<float> rgba;
  for (int i = 0; i < 64; ++i) rgba.insert(rgba.end(), {0.25f, 0.5f, 1.f / 255.f, 1.f});
  const DisplayImage plain = makeDisplayImage(rgba.data(), 8, 8, *raw);
  const DisplayImage dithered = makeDisplayImage(rgba.data(), 8, 8, *raw, quantizeOptions(8, true));
  EXPECT_EQ(dithered.values,
            makeDisplayImage(rgba.data(), 8, 8, *raw, quantizeOptions(8, true)).values);
  double sum[3] = {0, 0, 0};
  for (size_t p = 0; p < 64; ++p) {
    EXPECT_EQ(plain.values[p * 3 + 0], 64);   // 63.75 rounds
    EXPECT_EQ(plain.values[p * 3 + 1], 128);  // 127.5 rounds up
    for (int c = 0; c < 3; ++c) sum[c] += dithered.values[p * 3 + c];
    EXPECT_EQ(dithered.values[p * 3 + 2], 1);  // exactly representable: never dithered
  }
  EXPECT_DOUBLE_EQ(sum[0] / 64, 63.75);  // 48 of the 64 thresholds round 0.75 up
  EXPECT_DOUBLE_EQ(sum[1] / 64, 127.5);
  EXPECT_THROW(makeDisplayImage(rgba.data(), 8, 8, *raw, quantizeOptions(10)), InputError);
}

TEST(DisplayImage, NanBecomesBlack) {
  const auto raw = bundled()->displayView(kSrgbDisplay, "Raw");
  const float rgba[4] = {std::nanf(""), INFINITY, -INFINITY, 1.f};
  const DisplayImage image = makeDisplayImage(rgba, 1, 1, *raw);
  EXPECT_EQ(image.values, (std::vector<uint16_t>{0, 255, 0}));
}

}  // namespace
}  // namespace pf
