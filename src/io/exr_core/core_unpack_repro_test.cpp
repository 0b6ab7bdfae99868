// Minimal reproduction of why exr_core_scanlines.cpp unpacks rows itself: OpenEXRCore's own
// decode pipeline, asked for one channel of a four-channel half part. Pinned to OpenEXR 3.1
// (Debian 12), where the fast path is a workaround. Core runs in a child process, since on
// 3.1.5 it crashes there (earlier builds of the fast path saw another channel's values).
#include <OpenImageIO/imageio.h>
#include <OpenEXR/OpenEXRConfig.h>
#include <gtest/gtest.h>
#include <openexr.h>

#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "io/exr_test_support.h"

namespace pf {
namespace {

constexpr int kWidth = 8, kHeight = 4;

// RGBA half, ZIP: channel c of pixel i holds c + 1 + i / 64 (exact in half).
std::string writeRgbaHalf(const std::string& dir) {
  const std::string path = dir + "/rgba.exr";
  OIIO::ImageSpec spec(kWidth, kHeight, 4, OIIO::TypeHalf);
  spec.attribute("compression", "zip");
  std::vector<float> pixels(size_t(kWidth) * kHeight * 4);
  for (size_t i = 0; i < size_t(kWidth) * kHeight; ++i)
    for (size_t c = 0; c < 4; ++c) pixels[i * 4 + c] = float(c + 1) + float(i) / 64.f;
  auto out = OIIO::ImageOutput::create(path);
  EXPECT_TRUE(out && out->open(path, spec) && out->write_image(OIIO::TypeFloat, pixels.data()) &&
              out->close());
  return path;
}

// Decodes every row of `wanted` (a file channel name) as float through Core's default
// routines, with every other channel's decode_to_ptr left null.
std::vector<float> decodeOneChannelWithCore(const std::string& path, const std::string& wanted) {
  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  exr_context_t context = nullptr;
  std::vector<float> values(size_t(kWidth) * kHeight, -1.f);
  if (exr_start_read(&context, path.c_str(), &init) != EXR_ERR_SUCCESS) return {};
  int32_t linesPerChunk = 1;
  exr_get_scanlines_per_chunk(context, 0, &linesPerChunk);
  exr_decode_pipeline_t decoder = EXR_DECODE_PIPELINE_INITIALIZER;
  bool ok = true;
  for (int y = 0; y < kHeight && ok; y += linesPerChunk) {
    exr_chunk_info_t chunk;
    ok = exr_read_scanline_chunk_info(context, 0, y, &chunk) == EXR_ERR_SUCCESS;
    if (!ok) break;
    ok = (y == 0 ? exr_decoding_initialize(context, 0, &chunk, &decoder)
                 : exr_decoding_update(context, 0, &chunk, &decoder)) == EXR_ERR_SUCCESS;
    for (int c = 0; ok && c < decoder.channel_count; ++c) {
      exr_coding_channel_info_t& channel = decoder.channels[c];
      const bool isWanted = wanted == channel.channel_name;
      channel.decode_to_ptr =
          isWanted ? reinterpret_cast<uint8_t*>(values.data() + size_t(y) * kWidth) : nullptr;
      channel.user_data_type = EXR_PIXEL_FLOAT;
      channel.user_bytes_per_element = 4;
      channel.user_pixel_stride = 4;
      channel.user_line_stride = 4 * kWidth;
    }
    ok = ok && exr_decoding_choose_default_routines(context, 0, &decoder) == EXR_ERR_SUCCESS &&
         exr_decoding_run(context, 0, &decoder) == EXR_ERR_SUCCESS;
  }
  exr_decoding_destroy(context, &decoder);
  exr_finish(&context);
  return ok ? values : std::vector<float>{};
}

enum class Outcome { Correct, WrongValues, Failed, Crashed };

// Decodes G in a child process: exit 0 when every value is right, 1 when some are wrong,
// 2 when Core reports an error; a signal when Core crashes.
Outcome decodeGreenInChild(const std::string& path) {
  const pid_t child = fork();
  if (child == 0) {
    const std::vector<float> green = decodeOneChannelWithCore(path, "G");
    if (green.size() != size_t(kWidth) * kHeight) _exit(2);
    for (size_t i = 0; i < green.size(); ++i)
      if (green[i] != 2.f + float(i) / 64.f) _exit(1);
    _exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
  if (WIFSIGNALED(status)) return Outcome::Crashed;
  switch (WEXITSTATUS(status)) {
    case 0: return Outcome::Correct;
    case 1: return Outcome::WrongValues;
    default: return Outcome::Failed;
  }
}

TEST(OpenExrCore31Unpack, CannotDecodeOneHalfChannelOfFour) {
  exr_test::TempDir dir;
  const Outcome outcome = decodeGreenInChild(writeRgbaHalf(dir.path().string()));
  if (OPENEXR_VERSION_HEX >= 0x03020000) {
    EXPECT_EQ(outcome, Outcome::Correct);
    return;
  }
  // The bug the workaround exists for. When this fails, Core 3.1's unpack works for a
  // subset of channels: exr_core_scanlines.cpp could then run exr_decoding_run (with
  // decompress_fn set to libdeflate) instead of its own unpackRow.
  EXPECT_NE(outcome, Outcome::Correct) << "Core's unpack now decodes G correctly";
  EXPECT_NE(outcome, Outcome::Failed) << "Core refused the request instead";
}

}  // namespace
}  // namespace pf
