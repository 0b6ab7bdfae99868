// EXRs laid out as other tools write them, for the reader, comp, diff and sheet tests: a
// 10-part stereo file with a data window per part (OpenImageIO, a `view` per part), a
// single-part multi-view file with view-prefixed channels (OpenEXR's C++ API, as Nuke
// writes it), a luminance/chroma file (Imf::RgbaOutputFile, WRITE_YCA) and a deep file.
// Every pixel value is foreignValue(...), so tests can check what they read exactly.
#pragma once

#include <ImfArray.h>
#include <ImfChannelList.h>
#include <ImfDeepFrameBuffer.h>
#include <ImfDeepScanLineOutputFile.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <ImfPartType.h>
#include <ImfRgbaFile.h>
#include <ImfStandardAttributes.h>
#include <OpenImageIO/imageio.h>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/box2i.h"

namespace pf::foreign_exr {

// A value exact in float: view 0/1, layer 0..4, channel 0..3, pixel coordinates.
inline float foreignValue(int view, int layer, int channel, int x, int y) {
  return 100.f * float(view) + 10.f * float(layer) + float(channel) + 0.5f * float(x) +
         0.0625f * float(y);
}

struct ForeignLayer {
  std::string name;  // "" = the bare R,G,B,A
  std::vector<std::string> channels;
};

// The layers of both stereo files, in this order.
inline std::vector<ForeignLayer> stereoLayers() {
  return {{"", {"R", "G", "B", "A"}},
          {"diffuse", {"R", "G", "B"}},
          {"specular", {"R", "G", "B"}},
          {"forward", {"u", "v"}},
          {"depth", {"Z"}}};
}

inline const char* viewName(int view) {
  return view == 0 ? "left" : "right";
}

// The display window of both stereo files, and the data window of layer l in view v of the
// multi-part file: each part its own, some reaching outside the display window.
inline Box2i stereoDisplayWindow() {
  return Box2i::fromOriginSize(0, 0, 16, 12);
}
inline Box2i stereoPartWindow(int view, int layer) {
  if (layer == 0) return Box2i::fromOriginSize(0, 0, 16, 12);
  return Box2i::fromOriginSize(layer + 2 * view - 1, layer - view, 9 + view, 7 - layer / 2);
}

using ValueFunction = std::function<float(int view, int layer, int channel, int x, int y)>;
using WindowFunction = std::function<Box2i(int view, int layer)>;

// 10 parts (5 layers x left, right) through OpenImageIO: part names "rgba.left",
// "diffuse.right", ...; channels "R" or "diffuse.R" (no view in the name), a `view`
// attribute per part. `views` 1 writes the left view only.
inline void writeStereoMultipart(const std::string& path, int views = 2,
                                 const ValueFunction& value = foreignValue,
                                 const WindowFunction& window = stereoPartWindow) {
  const std::vector<ForeignLayer> layers = stereoLayers();
  std::vector<OIIO::ImageSpec> specs;
  for (int v = 0; v < views; ++v)
    for (size_t l = 0; l < layers.size(); ++l) {
      const Box2i w = window(v, int(l));
      OIIO::ImageSpec spec(w.width(), w.height(), int(layers[l].channels.size()), OIIO::TypeFloat);
      spec.x = w.minX;
      spec.y = w.minY;
      const Box2i d = stereoDisplayWindow();
      spec.full_x = d.minX;
      spec.full_y = d.minY;
      spec.full_width = d.width();
      spec.full_height = d.height();
      spec.channelnames.clear();
      for (const std::string& c : layers[l].channels)
        spec.channelnames.push_back(layers[l].name.empty() ? c : layers[l].name + "." + c);
      spec.alpha_channel = layers[l].name.empty() ? 3 : -1;
      spec.attribute(
          "oiio:subimagename",
          std::string(layers[l].name.empty() ? "rgba" : layers[l].name) + "." + viewName(v));
      spec.attribute("view", viewName(v));
      spec.attribute("compression", "zip");
      specs.push_back(spec);
    }
  auto out = OIIO::ImageOutput::create(path);
  if (!out || !out->open(path, int(specs.size()), specs.data()))
    throw std::runtime_error("cannot write " + path + ": " + OIIO::geterror());
  for (size_t s = 0; s < specs.size(); ++s) {
    const int v = int(s / layers.size()), l = int(s % layers.size());
    if (s > 0 && !out->open(path, specs[s], OIIO::ImageOutput::AppendSubimage))
      throw std::runtime_error("cannot append to " + path + ": " + out->geterror());
    const Box2i w = window(v, l);
    const int nc = int(layers[size_t(l)].channels.size());
    std::vector<float> pixels(size_t(w.width()) * size_t(w.height()) * size_t(nc));
    for (int y = w.minY; y < w.maxY; ++y)
      for (int x = w.minX; x < w.maxX; ++x)
        for (int c = 0; c < nc; ++c)
          pixels[(size_t(y - w.minY) * size_t(w.width()) + size_t(x - w.minX)) * size_t(nc) +
                 size_t(c)] = value(v, l, c, x, y);
    if (!out->write_image(OIIO::TypeFloat, pixels.data()))
      throw std::runtime_error("cannot write " + path + ": " + out->geterror());
  }
  out->close();
}

// The channel name of layer l, channel c in view v of a single-part multi-view file with
// `multiView` = [left, right]: the default view (left) has no view in its names.
inline std::string multiViewChannelName(int view, const ForeignLayer& layer,
                                        const std::string& channel) {
  std::string name = layer.name.empty() ? "" : layer.name + ".";
  if (view == 1) name += "right.";
  return name + channel;
}

// The data window of the single-part multi-view file.
inline Box2i multiViewWindow() {
  return Box2i::fromOriginSize(1, 2, 12, 9);
}

// One scanline part through OpenEXR's C++ API: multiView = [left, right], channels R, G, B,
// A, diffuse.R, ..., right.R, ..., diffuse.right.R, ... (layers 0, 1 and 3 of stereoLayers).
inline void writeMultiViewSinglePart(const std::string& path) {
  const Box2i w = multiViewWindow(), d = stereoDisplayWindow();
  Imf::Header header(Imath::Box2i({d.minX, d.minY}, {d.maxX - 1, d.maxY - 1}),
                     Imath::Box2i({w.minX, w.minY}, {w.maxX - 1, w.maxY - 1}));
  header.compression() = Imf::ZIP_COMPRESSION;
  Imf::addMultiView(header, {"left", "right"});
  const std::vector<ForeignLayer> all = stereoLayers();
  const std::vector<int> used = {0, 1, 3};
  std::vector<std::vector<float>> planes;
  std::vector<std::string> names;
  for (int v = 0; v < 2; ++v)
    for (int l : used)
      for (size_t c = 0; c < all[size_t(l)].channels.size(); ++c) {
        names.push_back(multiViewChannelName(v, all[size_t(l)], all[size_t(l)].channels[c]));
        header.channels().insert(names.back(), Imf::Channel(Imf::FLOAT));
        std::vector<float> plane(size_t(w.width()) * size_t(w.height()));
        for (int y = w.minY; y < w.maxY; ++y)
          for (int x = w.minX; x < w.maxX; ++x)
            plane[size_t(y - w.minY) * size_t(w.width()) + size_t(x - w.minX)] =
                foreignValue(v, l, int(c), x, y);
        planes.push_back(std::move(plane));
      }
  Imf::OutputFile out(path.c_str(), header);
  Imf::FrameBuffer fb;
  for (size_t i = 0; i < names.size(); ++i) {
    char* base = reinterpret_cast<char*>(planes[i].data() - w.minX -
                                         ptrdiff_t(w.minY) * ptrdiff_t(w.width()));
    fb.insert(names[i],
              Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * size_t(w.width())));
  }
  out.setFrameBuffer(fb);
  out.writePixels(w.height());
}

// The colour of the luminance/chroma file at (x, y): one hue, brightness rising with x and y,
// so chroma subsampling loses nothing but half rounding.
inline Imf::Rgba ycColor(int x, int y) {
  const float k = 0.25f + 0.0625f * float(x) + 0.03125f * float(y);
  return Imf::Rgba(0.8f * k, 0.4f * k, 0.2f * k, 1.f);
}

// A 10x8 luminance/chroma image at (2, 4) through Imf::RgbaOutputFile with WRITE_YCA (the
// window's origin is a multiple of the chroma sampling).
inline Box2i ycWindow() {
  return Box2i::fromOriginSize(2, 4, 10, 8);
}
inline void writeLuminanceChroma(const std::string& path) {
  const Box2i w = ycWindow();
  Imf::Header header(Imath::Box2i({0, 0}, {15, 11}),
                     Imath::Box2i({w.minX, w.minY}, {w.maxX - 1, w.maxY - 1}));
  std::vector<Imf::Rgba> pixels(size_t(w.width()) * size_t(w.height()));
  for (int y = w.minY; y < w.maxY; ++y)
    for (int x = w.minX; x < w.maxX; ++x)
      pixels[size_t(y - w.minY) * size_t(w.width()) + size_t(x - w.minX)] = ycColor(x, y);
  Imf::RgbaOutputFile out(path.c_str(), header, Imf::WRITE_YCA);
  out.setFrameBuffer(pixels.data() - w.minX - ptrdiff_t(w.minY) * ptrdiff_t(w.width()), 1,
                     size_t(w.width()));
  out.writePixels(w.height());
}

// A 4x3 deep scanline file (one Z sample per pixel) through OpenEXR's C++ API.
inline void writeDeep(const std::string& path) {
  const int width = 4, height = 3;
  Imf::Header header(width, height);
  header.setType(Imf::DEEPSCANLINE);
  header.compression() = Imf::ZIPS_COMPRESSION;
  header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
  std::vector<unsigned int> counts(size_t(width * height), 1);
  std::vector<float> depths(size_t(width * height));
  std::vector<float*> pointers(size_t(width * height));
  for (size_t i = 0; i < depths.size(); ++i) {
    depths[i] = 1.f + float(i);
    pointers[i] = &depths[i];
  }
  Imf::DeepScanLineOutputFile out(path.c_str(), header);
  Imf::DeepFrameBuffer fb;
  fb.insertSampleCountSlice(Imf::Slice(Imf::UINT, reinterpret_cast<char*>(counts.data()),
                                       sizeof(unsigned int), sizeof(unsigned int) * width));
  fb.insert("Z", Imf::DeepSlice(Imf::FLOAT, reinterpret_cast<char*>(pointers.data()),
                                sizeof(float*), sizeof(float*) * width, sizeof(float)));
  out.setFrameBuffer(fb);
  out.writePixels(height);
}

}  // namespace pf::foreign_exr
