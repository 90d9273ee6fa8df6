// Videos read back for tests with FFmpeg's decoders (MP4 and GIF alike): what a viewer would
// get, frame by frame. Built only with FFmpeg (ADVAT_HAVE_FFMPEG in the tests that link it).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace advat::lab {

struct DecodedVideo {
  int width = 0, height = 0;
  std::vector<uint64_t> frame_hashes;  // FNV-1a of each decoded frame's RGB bytes, in order
  std::vector<uint8_t> first_rgb;      // the first frame, row-major RGB
};

// Decodes every frame of `path`. Throws advat::Error naming the file if it cannot be read.
DecodedVideo decode_video(const std::string& path);

}  // namespace advat::lab
