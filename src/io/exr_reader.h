// Reads multilayer EXRs (single- or multi-part, any writer) by layer name.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/box2i.h"
#include "io/image_types.h"

namespace pf {

struct ChannelInfo {
  std::string fullName;   // as in the file, e.g. "diffuse.R" or "ViewLayer.Combined.R"
  std::string shortName;  // after the last dot: "R"
  PixelType type = PixelType::Float;
  int part = 0;
  int indexInPart = 0;
};

struct LayerInfo {
  // Everything before the last dot (and before the view name, in a multi-view file). Bare
  // channels (R,G,B,A,Z...) form "beauty" in the first part (of their view) and a layer
  // named after the part in later parts of a multi-part file.
  std::string name;
  // The view ("left", "right") in a multi-view file (a `multiView` attribute, or parts with
  // a `view` attribute); "" in a single-view file and for channels in no view. Layers are
  // keyed by (view, name).
  std::string view;
  std::vector<ChannelInfo> channels;
  PassClass passClass = PassClass::Lighting;  // from passforge metadata, else guessed
  Box2i dataWindow;  // its part's (the union, should its channels span parts)
};

// How a layer is shown and addressed: "diffuse", or "diffuse (right)" in a view.
std::string layerLabel(const LayerInfo& layer);
std::string layerLabel(const std::string& name, const std::string& view);

// The exact value of an attribute, for writers: OIIO cannot parse back every form it
// prints ("float2i", "rational2i", string arrays, timecodes lose their flags).
struct AttributeValue {
  int baseType = 0, aggregate = 1, semantics = 0, arrayLength = 0;  // OIIO TypeDesc fields
  std::vector<unsigned char> bytes;  // the value's bytes (numeric types)
  std::vector<std::string> strings;  // string types
};

// An attribute whose type ImageMetadata has no slot for (v2f, box2i, double, ...).
struct AttributeText {
  std::string type;                                    // OIIO's type name, e.g. "float2"
  std::string value;                                   // as OIIO prints it, e.g. "0, 0"
  std::optional<AttributeValue> exact = std::nullopt;  // from the reader; absent: parse `value`
};

struct PartInfo {
  std::string name;  // the part's "name" attribute ("" when absent)
  std::string view;  // the part's "view" attribute ("" when absent)
  std::string compression;
  Box2i dataWindow;
  Box2i displayWindow;
  bool tiled = false;
  ImageMetadata metadata;  // attributes of this part (string, int, float, m44f)
  std::map<std::string, AttributeText> otherAttributes;
};

class ExrFile {
 public:
  // Throws RuntimeError naming the file when it is missing, truncated or not an EXR, when
  // its header or chunk table promises more than the file holds, when a part is deep or
  // subsampled, or when a part decodes to more than the image-memory limit
  // (io/exr_header_check.h; checked before any reader allocates for the header).
  static std::unique_ptr<ExrFile> open(const std::string& path);
  virtual ~ExrFile() = default;

  virtual const std::string& path() const = 0;
  virtual const std::vector<PartInfo>& parts() const = 0;
  virtual const std::vector<LayerInfo>& layers() const = 0;
  // The layer `name` of the default view (or of no view).
  virtual const LayerInfo* findLayer(const std::string& name) const = 0;
  // The layer keyed (view, name); view "" finds as findLayer(name).
  virtual const LayerInfo* findLayer(const std::string& name, const std::string& view) const = 0;
  // The views of a multi-view file, the default view first; empty for a single-view file.
  virtual const std::vector<std::string>& views() const = 0;

  // Reads scanlines [y0, y1) (data-window coordinates relative to dataWindow.minY) of the
  // given channels as float, interleaved in the given order. All channels must come from
  // parts with the same data window (io/exr_window_read.h reads any mix). Safe to call from several
  // threads at once (each call uses its own ImageInput). Throws RuntimeError naming the file on
  // read errors (e.g. a truncated file).
  virtual void readChannels(const std::vector<const ChannelInfo*>& channels, int y0, int y1,
                            std::vector<float>& out) const = 0;

  // Where reads so far left the OpenEXRCore fast path for OIIO, and why: one line per part
  // and reason, for commands' --verbose. Empty when every read took the fast path.
  virtual std::vector<std::string> fallbackNotes() const = 0;

  // How many OpenImageIO ImageInputs this file has opened so far: 0 while OpenEXRCore parsed
  // the header and every read took the fast path (a test hook; OIIO is loaded only for those).
  virtual int imageInputsOpened() const { return 0; }

  // For comparing two files without decoding them (`passforge diff`, docs/exr-layout.md
  // "Comparing stored chunks"). How `part` stores its rows, as text: two parts with the same
  // non-empty text decode equal chunk bytes to equal values. "" when this reader cannot
  // compare the part's chunks (the default, tiled parts, compressions other than none, zips,
  // zip).
  virtual std::string storageLayout(int /*part*/) const { return ""; }
  // The packed sizes of the chunks holding rows [y0, y1) (relative to the part's data
  // window top) of `part`, and unless `bytes` is null their stored bytes one after another.
  // False when they cannot be read: the caller decodes instead, which reports the error.
  virtual bool storedChunks(int /*part*/, int /*y0*/, int /*y1*/, std::vector<uint64_t>& /*sizes*/,
                            std::vector<uint8_t>* /*bytes*/) const {
    return false;
  }
};

// "read F part 2 through OpenImageIO: why" lines for every note of `file`.
std::vector<std::string> describeReadFallbacks(const ExrFile& file);

}  // namespace pf
