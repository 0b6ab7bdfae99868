// Luminance/chroma EXRs (Y, RY, BY and optionally A, chroma sampled 2x2, as
// Imf::RgbaOutputFile writes with WRITE_YC): OpenImageIO refuses their subsampled channels,
// so they are read as RGB(A) through Imf::RgbaInputFile, which converts YC to RGB.
#pragma once

#include <memory>
#include <string>

#include "io/exr_reader.h"

namespace pf {

// An ExrFile of one part whose one layer ("beauty" for bare channels, else the channels'
// layer) holds R, G, B (and A when the file has it) as half. `layerPrefix` is the channels'
// layer with its dot ("" for bare Y, RY, BY). The pixels are decoded on the first read.
// Throws RuntimeError naming the file when OpenEXR cannot read it.
std::unique_ptr<ExrFile> openLuminanceChromaExr(const std::string& path,
                                                const std::string& layerPrefix);

}  // namespace pf
