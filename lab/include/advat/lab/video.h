// Video files of pictures, for watching what agents do: H.264 in MP4 (FFmpeg's libraries,
// encoder libx264) or an animated GIF (giflib), the format chosen by the file's extension.
// Either is optional at build time; video_support() says what this build can write.
#pragma once

#include <memory>
#include <string>

#include "advat/image.h"

namespace advat::lab {

// Whether this build writes videos with this extension (".mp4", ".gif").
bool video_support(const std::string& extension);
// Throws advat::Error naming `path` unless this build can write it: an extension other than
// .mp4 or .gif, or a build without the library for it ("built without video support").
void check_video_path(const std::string& path);

class VideoWriter {
 public:
  VideoWriter();
  ~VideoWriter();  // an unclosed file is removed, never left half written
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Starts `path` (.mp4 or .gif) for frames of width x height pixels at fps frames per
  // second. MP4 needs even sizes (H.264's 4:2:0 colour). Throws advat::Error naming the file:
  // another extension, a build without support for it, a bad size or rate, an unwritable
  // path.
  void open(const std::string& path, int width, int height, double fps);
  // Appends one frame of the opened size. Throws advat::Error naming the file otherwise.
  void add(const Image& frame);
  // Finishes the file (written to a temporary name and renamed, so a file at `path` is
  // always complete). Returns the frames written.
  int close();
  bool is_open() const { return impl_ != nullptr; }
  int frames() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace advat::lab
