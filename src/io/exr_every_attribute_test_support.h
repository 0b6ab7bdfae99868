// An EXR with an attribute of every EXR type, for the header agreement test
// (exr_core/exr_core_header_test.cpp): written with OpenEXR's C++ API in three parts
// (scanline; tiled mip-mapped cube map; tiled one-level with rounding up), plus one attribute
// of a type no library knows (its type name patched in the bytes).
#pragma once

#include <ImfBoxAttribute.h>
#include <ImfChannelList.h>
#include <ImfChromaticitiesAttribute.h>
#include <ImfDeepImageStateAttribute.h>
#include <ImfDoubleAttribute.h>
#include <ImfEnvmapAttribute.h>
#include <ImfFloatAttribute.h>
#include <ImfFloatVectorAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIntAttribute.h>
#include <ImfKeyCodeAttribute.h>
#include <ImfLineOrderAttribute.h>
#include <ImfMatrixAttribute.h>
#include <ImfMultiPartOutputFile.h>
#include <ImfMultiView.h>
#include <ImfOutputPart.h>
#include <ImfPartType.h>
#include <ImfPreviewImageAttribute.h>
#include <ImfRationalAttribute.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>
#include <ImfStringVectorAttribute.h>
#include <ImfTiledOutputPart.h>
#include <ImfTimeCodeAttribute.h>
#include <ImfVecAttribute.h>

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace pf::foreign_exr {

// Every EXR attribute type, and the names OIIO renames, collides or derives from.
inline void addEveryAttributeType(Imf::Header& h) {
  using namespace Imf;
  h.insert("a_box2i", Box2iAttribute(Imath::Box2i({-1, 2}, {3, 40})));
  h.insert("a_box2f", Box2fAttribute(Imath::Box2f({1.5f, -2.f}, {3.25f, 4.f})));
  h.insert("a_v2i", V2iAttribute({1, -2}));
  h.insert("a_v2f", V2fAttribute({1.5f, 0.1f}));
  h.insert("a_v2d", V2dAttribute({1.5, 0.1}));
  h.insert("a_v3i", V3iAttribute({1, 2, -3}));
  h.insert("a_v3f", V3fAttribute({1.5f, 2.f, 0.3f}));
  h.insert("a_v3d", V3dAttribute({1.5, 2.0, 0.3}));
  h.insert("a_m33f", M33fAttribute(Imath::M33f(1, 2, 3, 4, 5, 6, 7, 8, 9.5f)));
  h.insert("a_m33d", M33dAttribute(Imath::M33d(1, 2, 3, 4, 5, 6, 7, 8, 0.1)));
  h.insert("a_m44d",
           M44dAttribute(Imath::M44d(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 0.1)));
  h.insert("a_m44f",
           M44fAttribute(Imath::M44f(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 0.1f)));
  h.insert("a_double", DoubleAttribute(0.1));
  h.insert("a_float", FloatAttribute(-0.0f));
  h.insert("a_int", IntAttribute(-7));
  h.insert("a_floatvector", FloatVectorAttribute({1.f, 2.f, 0.1f}));
  h.insert("a_stringvector", StringVectorAttribute({"a", "", "with space", "d"}));
  h.insert("a_string", StringAttribute("plain"));
  h.insert("a_empty_string", StringAttribute(""));                     // OIIO drops it
  h.insert("a_nul_string", StringAttribute(std::string("\0abc", 4)));  // OIIO keeps ""
  h.insert("a_rational", RationalAttribute(Rational(-3, 7)));
  h.insert("a_rational_reduced", RationalAttribute(Rational(4, 4000000000u)));  // 1/1e9
  h.insert("a_rational_dropped", RationalAttribute(Rational(3, 4000000000u)));  // no int pair
  h.insert("a_timecode", TimeCodeAttribute(TimeCode(1, 2, 3, 4, true, false, true, false, 5, 6, 7,
                                                    8, 9, 10, 11, 12)));
  h.insert("a_keycode", KeyCodeAttribute(KeyCode(1, 2, 3, 4, 5, 4, 20)));
  h.insert("a_chromaticities", ChromaticitiesAttribute(Chromaticities()));
  h.insert("a_lineOrder", LineOrderAttribute(DECREASING_Y));         // OIIO drops it
  h.insert("a_deepImageState", DeepImageStateAttribute(DIS_TIDY));   // OIIO drops it
  h.insert("a_preview", PreviewImageAttribute(PreviewImage(2, 3)));  // OIIO drops it
  h.insert("a_envmap", EnvmapAttribute(ENVMAP_CUBE));                // not named envmap
  h.insert("a_patched_opaque", IntAttribute(5));  // its type becomes "qqq" (patchOpaque)
  // Standard attributes OIIO renames, and names that collide but for case.
  addOwner(h, "owner");
  h.insert("Copyright", StringAttribute("upper"));
  addComments(h, "comments");
  addCapDate(h, "2024:01:02 03:04:05");
  addFramesPerSecond(h, Rational(24000, 1001));
  addTimeCode(h, TimeCode(10, 20, 30, 4));
  addKeyCode(h, KeyCode(7, 6, 5, 4, 3, 4, 64));
  addChromaticities(h, Chromaticities({0.7f, 0.3f}, {0.2f, 0.7f}, {0.1f, 0.05f}, {0.32f, 0.33f}));
  addXDensity(h, 72.f);
  h.pixelAspectRatio() = 2.f;  // YResolution 144
  addExpTime(h, 0.01f);
  addAperture(h, 2.8f);
  addUtcOffset(h, 3600.f);
  addWorldToCamera(h, Imath::M44f(2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1));
  addWorldToNDC(h, Imath::M44f(3, 0, 0, 0, 0, 3, 0, 0, 0, 0, 3, 0, 1, 2, 3, 1));
  h.insert("cameraTransform",
           M44fAttribute(Imath::M44f(5, 0, 0, 0, 0, 5, 0, 0, 0, 0, 5, 0, 0, 0, 0, 1)));
  h.insert("dwaCompressionLevel", FloatAttribute(45.f));
  h.insert("maxSamplesPerPixel", IntAttribute(3));
  h.insert("Compression", StringAttribute("shadows compression"));
  h.insert("TextureFormat", StringAttribute("shadows textureformat"));
  h.insert("OIIO:Shouting", StringAttribute("kept: OIIO drops oiio: in lower case only"));
  h.insert("oiio:ColorSpace", StringAttribute("dropped"));
  h.insert("wrapmodes", StringAttribute("clamp,clamp"));
  Imf::addMultiView(h, {"left", "right"});
}

// Replaces the type of "a_patched_opaque" ("int") by "qqq", a type no reader knows.
inline void patchOpaque(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const std::string key("a_patched_opaque\0int\0", 21);
  const size_t at = bytes.find(key);
  if (at == std::string::npos) throw std::runtime_error("no a_patched_opaque in " + path);
  bytes.replace(at + 17, 3, "qqq");
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// Channels whose OIIO order differs from the file's: R, G, B, A, real/imag, a position layer,
// Alpha and Z in any case.
inline void addReorderedChannels(Imf::ChannelList& channels) {
  for (const char* name : {"A", "B", "G", "R", "Y", "imag", "real", "N.Z", "N.Y", "N.X", "N.W",
                           "aa.z", "aa.Z", "aa.alpha", "aa.zz", "aa.Zback", "id"})
    channels.insert(name, Imf::Channel(std::string(name) == "id" ? Imf::UINT : Imf::HALF));
}

inline void writeEveryAttributeType(const std::string& path) {
  using namespace Imf;
  std::vector<Header> headers;
  Header scan(16, 12);
  scan.setName("scan.part");
  scan.setType(SCANLINEIMAGE);
  scan.setView("left");
  scan.compression() = ZIP_COMPRESSION;
  addReorderedChannels(scan.channels());
  addEveryAttributeType(scan);
  headers.push_back(scan);

  // Parts share the display window and pixel aspect ratio (OpenEXR requires it).
  Header cube(16, 12, 2.f, {0, 0}, 1.f, INCREASING_Y, PIZ_COMPRESSION);
  cube.dataWindow() = Imath::Box2i({0, 0}, {7, 47});  // a cube map: six 8x8 faces
  cube.setName("cube");
  cube.setType(TILEDIMAGE);
  cube.setTileDescription(TileDescription(4, 4, MIPMAP_LEVELS, ROUND_UP));
  cube.channels().insert("R", Channel(FLOAT));
  addEnvmap(cube, ENVMAP_CUBE);
  headers.push_back(cube);

  Header latlong(16, 12, 2.f, {0, 0}, 1.f, INCREASING_Y, DWAB_COMPRESSION);
  latlong.dataWindow() = Imath::Box2i({0, 0}, {15, 7});
  latlong.setName("latlong");
  latlong.setType(TILEDIMAGE);
  latlong.setTileDescription(TileDescription(8, 8, ONE_LEVEL, ROUND_DOWN));
  latlong.channels().insert("Y", Channel(HALF));
  addEnvmap(latlong, ENVMAP_LATLONG);
  headers.push_back(latlong);

  {
    MultiPartOutputFile out(path.c_str(), headers.data(), int(headers.size()));
    FrameBuffer empty;  // every channel written as zeros
    OutputPart part0(out, 0);
    part0.setFrameBuffer(empty);
    part0.writePixels(12);
    for (int p = 1; p < 3; ++p) {
      TiledOutputPart part(out, p);
      part.setFrameBuffer(empty);
      for (int l = 0; l < part.numLevels(); ++l)
        part.writeTiles(0, part.numXTiles(l) - 1, 0, part.numYTiles(l) - 1, l);
    }
  }
  patchOpaque(path);
}

}  // namespace pf::foreign_exr
