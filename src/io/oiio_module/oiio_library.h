// What passforge asks of libOpenImageIO proper, behind plain virtual interfaces.
//
// Debian builds libOpenImageIO with every format plugin linked in, so loading it loads 258
// more shared libraries (FFmpeg, OpenCV, DCMTK, OpenVDB, ...): 0.2-0.6 s per process, most
// of a small comp or diff. The implementation therefore lives in a module of its own
// (libpassforge_oiio.so, built from this folder), which io/oiio_loader.h loads on first use:
// a render, comp or diff that reads and writes only what OpenEXRCore handles never loads it.
//
// Only standard types and libOpenImageIO_Util's (TypeDesc, ParamValueList: 9 libraries, cheap)
// cross this boundary, and failures come back as text: the module links nothing of passforge.
#pragma once

#include <OpenImageIO/paramlist.h>
#include <OpenImageIO/typedesc.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "io/texture_modes.h"

namespace pf::oiio {

// Bumped whenever anything below changes, so a stale module is refused, not misused.
inline constexpr int kInterfaceVersion = 2;

// One subimage as OpenImageIO's ImageSpec describes it (the fields passforge uses).
struct ImageLayout {
  int x = 0, y = 0, width = 0, height = 0;                  // data window
  int fullX = 0, fullY = 0, fullWidth = 0, fullHeight = 0;  // display window
  int tileWidth = 0, tileHeight = 0;                        // 0: scanlines
  std::vector<std::string> channelNames;
  std::vector<OIIO::TypeDesc> channelFormats;  // one per channel; empty: all `format`
  OIIO::TypeDesc format = OIIO::TypeDesc::UINT8;
  int alphaChannel = -1, zChannel = -1;
  bool deep = false;
  // Writing: `extraAttributes` are added first as they are (ParamValueList::add_or_replace),
  // then `attributes` set one by one as ImageSpec::attribute does (a same-named attribute,
  // in any case, is replaced). Reading: every attribute is in `attributes`.
  OIIO::ParamValueList extraAttributes;
  OIIO::ParamValueList attributes;

  OIIO::TypeDesc channelFormat(int c) const {
    return size_t(c) < channelFormats.size() ? channelFormats[size_t(c)] : format;
  }
};

// An open image file (OIIO::ImageInput). Calls on one reader must not overlap.
class ImageReader {
 public:
  virtual ~ImageReader() = default;
  virtual int subimageCount() const = 0;
  // Moves to `subimage` and describes it; false (see error()) when it cannot.
  virtual bool seek(int subimage, ImageLayout& layout) = 0;
  // Rows [y0, y1) (file coordinates) of channels [chBegin, chEnd) as interleaved float.
  virtual bool readScanlines(int subimage, int y0, int y1, int chBegin, int chEnd, float* out) = 0;
  // Whole tiles covering columns [x0, x1) and rows [y0, y1), as interleaved float.
  virtual bool readTiles(int subimage, int x0, int x1, int y0, int y1, int chBegin, int chEnd,
                         float* out) = 0;
  // The finest level of subimage 0, channels [chBegin, chEnd), `xstride` bytes per pixel.
  virtual bool readImage(int chBegin, int chEnd, float* out, std::ptrdiff_t xstride) = 0;
  virtual bool hasError() const = 0;
  virtual std::string error() = 0;  // and clears it
};

// A file being written (OIIO::ImageOutput).
class ImageWriter {
 public:
  virtual ~ImageWriter() = default;
  virtual bool supportsMultiImage() const = 0;
  // Declares every subimage up front (a multi-part EXR), then writes the first.
  virtual bool open(const std::string& path, const std::vector<ImageLayout>& subimages) = 0;
  // Moves on to the next declared subimage.
  virtual bool appendSubimage(const std::string& path, const ImageLayout& layout) = 0;
  // Rows [y0, y1) in file coordinates, all channels, contiguous, of type `format`.
  virtual bool writeScanlines(int y0, int y1, OIIO::TypeDesc format, const void* data) = 0;
  virtual bool writeImage(OIIO::TypeDesc format, const void* data, std::ptrdiff_t xstride) = 0;
  virtual bool close() = 0;
  virtual bool hasError() const = 0;
  virtual std::string error() = 0;  // and clears it
};

// Filtered lookups in tiled, mip-mapped files (an OIIO TextureSystem of its own).
class TextureSystem {
 public:
  virtual ~TextureSystem() = default;
  // The handle of `file`, opened now; null when it cannot be read (see error()).
  virtual void* handle(const std::string& file) = 0;
  // RGBA at (s, t) with the st derivatives; gray files read as gray, missing alpha as 1.
  // Thread-safe.
  virtual bool lookup(void* handle, TextureWrap wrap, TextureFilter filter, float s, float t,
                      float dsdx, float dtdx, float dsdy, float dtdy, float rgba[4]) const = 0;
  virtual std::string error() const = 0;  // and clears it
};

// A texture read, optionally color converted, and written as a tiled, mip-mapped EXR.
struct TexturePreparation {
  std::string source;  // any format OIIO reads
  std::string output;  // the EXR to write (a temporary name; the caller renames it)
  // Called with the source's size before its pixels are decoded; may throw to refuse it.
  std::function<void(int width, int height, int channels)> checkSize;
  // Converts unpremultiplied RGBA floats in place; empty: the pixels are copied as they are
  // (data textures), otherwise they become RGBA half, premultiplied.
  std::function<void(float* rgba, size_t pixels)> convert;
  std::string workingSpace;  // recorded as "passforge/colorSpace" when converting
};

enum class PrepareResult { Done, CannotRead, CannotWrite };

class Library {
 public:
  virtual ~Library() = default;
  // Opens `path` with the reader of `format` ("openexr"), or by its name when "".
  virtual std::unique_ptr<ImageReader> openReader(const std::string& path,
                                                  const std::string& format,
                                                  std::string& error) const = 0;
  // A writer for `formatOrPath` ("openexr", or a file name whose extension picks it).
  virtual std::unique_ptr<ImageWriter> createWriter(const std::string& formatOrPath,
                                                    std::string& error) const = 0;
  virtual std::unique_ptr<TextureSystem> createTextureSystem() const = 0;
  virtual PrepareResult prepareTexture(const TexturePreparation& request,
                                       std::string& error) const = 0;
  // The width `text` takes at `size` pixels in `font` (a name or a .ttf path; "": OIIO's
  // default), or -1 when the font cannot be loaded.
  virtual int textWidth(const std::string& text, int size, const std::string& font) const = 0;
  // Draws `text` with its baseline at (x, y) into `rgba`, float RGBA rows of `width`.
  virtual bool drawText(float* rgba, int width, int height, int x, int y, const std::string& text,
                        int size, const std::string& font, const float color[4]) const = 0;
};

}  // namespace pf::oiio

// The module's one exported symbol: its Library, or null when `interfaceVersion` is not the
// version it was built with.
extern "C" const pf::oiio::Library* passforge_oiio_library(int interfaceVersion);
