// Tests of the render EXR writer: layout, pixel types, metadata and atomicity.
#include "io/exr_writer.h"

#include <OpenImageIO/imageio.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/exr_test_support.h"
#include "io/exr_writer_internal.h"

namespace pf {
namespace {

using exr_test::halfRounded;
using exr_test::makeTestImage;
using exr_test::TempDir;
using ::testing::HasSubstr;

namespace fs = std::filesystem;

struct OiioPart {
  OIIO::ImageSpec spec;
  std::vector<float> pixels;  // all channels, as float
};

std::vector<OiioPart> readWithOiio(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  EXPECT_TRUE(in) << OIIO::geterror();
  std::vector<OiioPart> parts;
  if (!in) return parts;
  for (int s = 0; in->seek_subimage(s, 0); ++s) {
    OiioPart part{in->spec(), {}};
    part.pixels.resize(size_t(part.spec.image_pixels()) * size_t(part.spec.nchannels));
    EXPECT_TRUE(in->read_image(s, 0, 0, part.spec.nchannels, OIIO::TypeFloat, part.pixels.data()))
        << in->geterror();
    parts.push_back(std::move(part));
  }
  in->geterror();  // the failed seek past the last part
  return parts;
}

int channelIndex(const OIIO::ImageSpec& spec, const std::string& name) {
  for (int c = 0; c < spec.nchannels; ++c)
    if (spec.channelnames[c] == name) return c;
  return -1;
}

// Every channel of every layer is somewhere in `parts` with the right type and values.
void expectLayersStored(const RenderImage& image, const std::vector<OiioPart>& parts) {
  const size_t pixelCount = size_t(image.dataWindow.width()) * size_t(image.dataWindow.height());
  for (const ImageLayer& layer : image.layers) {
    for (size_t c = 0; c < layer.channels.size(); ++c) {
      const std::string name = layer.exrChannelName(c);
      const OiioPart* found = nullptr;
      int index = -1;
      for (const OiioPart& part : parts)
        if ((index = channelIndex(part.spec, name)) >= 0) {
          found = &part;
          break;
        }
      ASSERT_NE(found, nullptr) << name;
      bool half = layer.type == PixelType::Half && layer.passClass != PassClass::Data;
      EXPECT_EQ(found->spec.channelformat(index), half ? OIIO::TypeHalf : OIIO::TypeFloat) << name;
      const size_t n = size_t(found->spec.nchannels);
      for (size_t p = 0; p < pixelCount; ++p) {
        float written = layer.pixels[p * layer.channels.size() + c];
        ASSERT_EQ(found->pixels[p * n + size_t(index)], half ? halfRounded(written) : written)
            << name << " pixel " << p;
      }
    }
  }
}

TEST(ExrWriter, SinglePartHasAllChannelsWithTheirTypesAndValues) {
  TempDir dir;
  const RenderImage image = makeTestImage();
  writeExr(dir.file("out.exr"), image, {});

  std::vector<OiioPart> parts = readWithOiio(dir.file("out.exr"));
  ASSERT_EQ(parts.size(), 1u);
  const OIIO::ImageSpec& spec = parts[0].spec;
  std::vector<std::string> names(spec.channelnames.begin(), spec.channelnames.end());
  EXPECT_THAT(names, ::testing::UnorderedElementsAre("R", "G", "B", "A", "diffuse.R", "diffuse.G",
                                                     "diffuse.B", "depth.Z", "N.X", "N.Y", "N.Z",
                                                     "instance_id.X"));
  EXPECT_EQ(spec.get_string_attribute("compression"), "zip");
  EXPECT_EQ(spec.get_string_attribute("colorInteropID"), "lin_ap1_scene");
  expectLayersStored(image, parts);
}

TEST(ExrWriter, DataWindowIsTheRegionAndDisplayWindowTheFrame) {
  TempDir dir;
  writeExr(dir.file("out.exr"), makeTestImage(), {});
  const OIIO::ImageSpec spec = readWithOiio(dir.file("out.exr")).at(0).spec;
  EXPECT_EQ(spec.x, 3);
  EXPECT_EQ(spec.y, 2);
  EXPECT_EQ(spec.width, 10);
  EXPECT_EQ(spec.height, 7);
  EXPECT_EQ(spec.full_x, 0);
  EXPECT_EQ(spec.full_y, 0);
  EXPECT_EQ(spec.full_width, 16);
  EXPECT_EQ(spec.full_height, 12);
}

TEST(ExrWriter, WritesMetadataAndThePassesAttribute) {
  TempDir dir;
  const RenderImage image = makeTestImage();
  writeExr(dir.file("out.exr"), image, {});
  const OIIO::ImageSpec spec = readWithOiio(dir.file("out.exr")).at(0).spec;

  EXPECT_EQ(spec.get_string_attribute("software"), "passforge test");
  EXPECT_EQ(spec.get_int_attribute("passforge/nonFinite"), 2);
  EXPECT_EQ(spec.get_float_attribute("passforge/exposure"), 1.5f);
  for (const char* name : {"worldToCamera", "worldToNDC"}) {
    const OIIO::ParamValue* m = spec.find_attribute(name);
    ASSERT_NE(m, nullptr) << name;
    EXPECT_EQ(m->type(), OIIO::TypeMatrix44) << name;
    const Mat4& expected = image.metadata.matrices.at(name);
    const float* stored = static_cast<const float*>(m->data());
    for (int i = 0; i < 16; ++i) EXPECT_EQ(stored[i], expected.getValue()[i]) << name;
  }

  nlohmann::json passes = nlohmann::json::parse(spec.get_string_attribute("passforge/passes"));
  ASSERT_EQ(passes.size(), image.layers.size());
  EXPECT_EQ(passes[0], nlohmann::json({{"name", "beauty"},
                                       {"class", "beauty"},
                                       {"channels", {"R", "G", "B", "A"}},
                                       {"type", "half"}}));
  EXPECT_EQ(passes[1]["name"], "diffuse");
  EXPECT_EQ(passes[1]["class"], "lighting");
  EXPECT_EQ(passes[3]["channels"], nlohmann::json({"X", "Y", "Z"}));
  // instance_id was handed over as half; data passes are written (and described) as float.
  EXPECT_EQ(
      passes[4],
      nlohmann::json(
          {{"name", "instance_id"}, {"class", "data"}, {"channels", {"X"}}, {"type", "float"}}));
}

TEST(ExrWriter, MultipartWritesOnePartPerPassWithMetadataInEach) {
  TempDir dir;
  const RenderImage image = makeTestImage();
  writeExr(dir.file("out.exr"), image, {"piz", true});

  std::vector<OiioPart> parts = readWithOiio(dir.file("out.exr"));
  ASSERT_EQ(parts.size(), 5u);
  const std::vector<std::string> partNames = {"rgba", "diffuse", "depth", "N", "instance_id"};
  const std::vector<std::vector<std::string>> partChannels = {
      {"R", "G", "B", "A"},
      {"diffuse.R", "diffuse.G", "diffuse.B"},
      {"depth.Z"},
      {"N.X", "N.Y", "N.Z"},
      {"instance_id.X"}};
  for (size_t p = 0; p < parts.size(); ++p) {
    const OIIO::ImageSpec& spec = parts[p].spec;
    EXPECT_EQ(spec.get_string_attribute("name"), partNames[p]);
    std::vector<std::string> names(spec.channelnames.begin(), spec.channelnames.end());
    EXPECT_THAT(names, ::testing::UnorderedElementsAreArray(partChannels[p])) << partNames[p];
    EXPECT_EQ(spec.get_string_attribute("compression"), "piz");
    EXPECT_EQ(spec.get_string_attribute("software"), "passforge test");
    EXPECT_NE(spec.find_attribute("worldToCamera"), nullptr);
    EXPECT_EQ(spec.get_string_attribute("colorInteropID"), p < 2 ? "lin_ap1_scene" : "data");
    EXPECT_EQ(spec.width, 10);
    EXPECT_EQ(spec.full_width, 16);
  }
  expectLayersStored(image, parts);
}

TEST(ExrWriter, LossyCompressionMovesDataPassesToALosslessDataPart) {
  TempDir dir;
  const RenderImage image = makeTestImage();
  writeExr(dir.file("out.exr"), image, {"dwab", false});

  std::vector<OiioPart> parts = readWithOiio(dir.file("out.exr"));
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].spec.get_string_attribute("name"), "rgba");
  EXPECT_EQ(parts[0].spec.get_string_attribute("compression"), "dwab");
  EXPECT_EQ(parts[0].spec.get_string_attribute("colorInteropID"), "lin_ap1_scene");
  EXPECT_EQ(parts[0].spec.nchannels, 7);  // beauty + diffuse
  EXPECT_EQ(parts[1].spec.get_string_attribute("name"), "data");
  EXPECT_EQ(parts[1].spec.get_string_attribute("compression"), "zip");
  EXPECT_EQ(parts[1].spec.get_string_attribute("colorInteropID"), "data");
  std::vector<std::string> names(parts[1].spec.channelnames.begin(),
                                 parts[1].spec.channelnames.end());
  EXPECT_THAT(names,
              ::testing::UnorderedElementsAre("depth.Z", "N.X", "N.Y", "N.Z", "instance_id.X"));
  // Data passes are bit-exact; only the colour part went through dwab.
  RenderImage dataOnly = image;
  dataOnly.layers.erase(dataOnly.layers.begin(), dataOnly.layers.begin() + 2);
  expectLayersStored(dataOnly, {parts[1]});
}

TEST(ExrWriter, LossyMultipartKeepsDataPartsZipped) {
  TempDir dir;
  writeExr(dir.file("out.exr"), makeTestImage(), {"dwaa:45", true});
  std::vector<OiioPart> parts = readWithOiio(dir.file("out.exr"));
  ASSERT_EQ(parts.size(), 5u);
  EXPECT_EQ(parts[0].spec.get_string_attribute("compression"), "dwaa");
  EXPECT_EQ(parts[1].spec.get_string_attribute("compression"), "dwaa");
  for (size_t p = 2; p < 5; ++p)
    EXPECT_EQ(parts[p].spec.get_string_attribute("compression"), "zip");
}

TEST(ExrWriter, RejectsUnknownCompressionListingTheValidNames) {
  TempDir dir;
  try {
    writeExr(dir.file("out.exr"), makeTestImage(), {"lzw", false});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'lzw'"));
    EXPECT_THAT(e.what(), HasSubstr("none, rle, zip, zips, piz, pxr24, b44, b44a, dwaa, dwab"));
  }
  EXPECT_THROW(writeExr(dir.file("out.exr"), makeTestImage(), {"zip:12", false}), InputError);
  EXPECT_THROW(writeExr(dir.file("out.exr"), makeTestImage(), {"piz:3", false}), InputError);
  EXPECT_THROW(writeExr(dir.file("out.exr"), makeTestImage(), {"dwaa:x", false}), InputError);
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(ExrWriter, ClassifiesLossyCompressions) {
  for (const char* lossy : {"dwaa", "dwab", "dwaa:45", "b44", "b44a", "pxr24"})
    EXPECT_TRUE(isLossyCompression(lossy)) << lossy;
  for (const char* lossless : {"none", "rle", "zip", "zips", "piz", "zip:9"})
    EXPECT_FALSE(isLossyCompression(lossless)) << lossless;
}

TEST(ExrWriter, RejectsALayerWithTheWrongPixelCount) {
  TempDir dir;
  RenderImage image = makeTestImage();
  image.layers[1].pixels.pop_back();
  try {
    writeExr(dir.file("out.exr"), image, {});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'diffuse'"));
  }
}

std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<std::string> directoryEntries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  return names;
}

TEST(ExrWriter, FailureMidWriteLeavesTheOldFileAndNoTemporary) {
  TempDir dir;
  const std::string dest = dir.file("out.exr");
  std::ofstream(dest) << "previous render";

  std::string tempSeen;
  auto failAfterFirstPart = [&](const std::string& tempPath, int part) {
    tempSeen = tempPath;
    EXPECT_TRUE(fs::exists(tempPath));  // the failure really happens mid-write
    if (part == 0) throw RuntimeError("injected failure");
  };
  EXPECT_THROW(detail::writeExrAtomically(dest, makeTestImage(), {"zip", true}, failAfterFirstPart),
               RuntimeError);

  EXPECT_EQ(fs::path(tempSeen).parent_path(), dir.path());  // same directory: rename is atomic
  EXPECT_THAT(fs::path(tempSeen).filename().string(), ::testing::StartsWith(".out.exr.tmp-"));
  EXPECT_EQ(fileText(dest), "previous render");
  EXPECT_THAT(directoryEntries(dir.path()), ::testing::ElementsAre("out.exr"));
}

TEST(ExrWriter, HookSeesEveryPartOfASuccessfulWrite) {
  TempDir dir;
  std::vector<int> parts;
  detail::writeExrAtomically(dir.file("out.exr"), makeTestImage(), {"dwab", false},
                             [&](const std::string&, int part) { parts.push_back(part); });
  EXPECT_THAT(parts, ::testing::ElementsAre(0, 1));
  EXPECT_THAT(directoryEntries(dir.path()), ::testing::ElementsAre("out.exr"));
}

TEST(ExrWriter, OiioFailureNamesTheDestination) {
  TempDir dir;
  const std::string dest = dir.file("missing-dir/out.exr");
  try {
    writeExr(dest, makeTestImage(), {});
    FAIL() << "expected RuntimeError";
  } catch (const RuntimeError& e) {
    EXPECT_THAT(e.what(), HasSubstr(dest));
  }
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(ExrWriter, FailedRenameLeavesTheDestinationAndNoTemporary) {
  TempDir dir;
  // A non-empty directory appears where the file should go while it is written (after the
  // destination was checked): the final rename fails.
  const std::string dest = dir.file("out.exr");
  auto makeDirectory = [&](const std::string&, int) {
    fs::create_directory(dest);
    std::ofstream(dir.file("out.exr/keep.txt")) << "keep";
  };
  try {
    detail::writeExrAtomically(dest, makeTestImage(), {}, makeDirectory);
    FAIL() << "expected RuntimeError";
  } catch (const RuntimeError& e) {
    EXPECT_THAT(e.what(), HasSubstr(dest));
  }
  EXPECT_EQ(fileText(dir.file("out.exr/keep.txt")), "keep");
  EXPECT_THAT(directoryEntries(dir.path()), ::testing::ElementsAre("out.exr"));
}

TEST(ExrWriter, ANonRegularDestinationIsRefusedBeforeWriting) {
  TempDir dir;
  const std::string dest = dir.file("out.exr");
  fs::create_directory(dest);
  bool wrote = false;
  try {
    detail::writeExrAtomically(dest, makeTestImage(), {},
                               [&](const std::string&, int) { wrote = true; });
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'" + dest + "' is a directory, not a regular file"));
  }
  EXPECT_FALSE(wrote);
  EXPECT_THAT(directoryEntries(dir.path()), ::testing::ElementsAre("out.exr"));
}

TEST(ExrWriter, WritesThroughASymbolicLink) {
  TempDir dir;
  std::ofstream(dir.file("v1.exr")) << "previous render";
  fs::create_symlink("v1.exr", dir.file("latest.exr"));
  writeExr(dir.file("latest.exr"), makeTestImage(), {});
  EXPECT_TRUE(fs::is_symlink(dir.file("latest.exr")));
  EXPECT_EQ(readWithOiio(dir.file("v1.exr")).size(), 1u);
  EXPECT_THAT(directoryEntries(dir.path()),
              ::testing::UnorderedElementsAre("latest.exr", "v1.exr"));
}

TEST(ExrWriter, ReplacesAnExistingFile) {
  TempDir dir;
  const std::string dest = dir.file("out.exr");
  std::ofstream(dest) << "previous render";
  writeExr(dest, makeTestImage(), {});
  EXPECT_EQ(readWithOiio(dest).size(), 1u);
  EXPECT_THAT(directoryEntries(dir.path()), ::testing::ElementsAre("out.exr"));
}

}  // namespace
}  // namespace pf
