#include "advat/lab/video.h"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <unordered_map>
#include <vector>

#include "advat/error.h"

#ifdef ADVAT_HAVE_FFMPEG
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}
#endif
#ifdef ADVAT_HAVE_GIF
#include <fcntl.h>
#include <gif_lib.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#endif

namespace advat::lab {
namespace fs = std::filesystem;

// One open file of one format; the writer checks sizes and names the file in errors.
struct VideoWriter::Impl {
  std::string path, part;  // part: the temporary name written until close()
  int width = 0, height = 0, frames = 0;
  virtual ~Impl() = default;
  virtual void add(const Image& frame) = 0;
  virtual void finish() = 0;
};

namespace {

std::string extension_of(const std::string& path) {
  std::string e = fs::path(path).extension().string();
  for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

#ifdef ADVAT_HAVE_FFMPEG
std::string av_error(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

// H.264 (libx264) in MP4, one thread so that the same frames give the same bytes.
class Mp4Writer : public VideoWriter::Impl {
 public:
  Mp4Writer(int w, int h, double fps, const std::string& part, const std::string& path) {
    auto fail = [&](const std::string& what, int code) {
      release();
      throw Error(fmt::format("{}: {}{}", path, what, code < 0 ? ": " + av_error(code) : ""));
    };
    av_log_set_level(AV_LOG_ERROR);  // libx264's statistics are not the program's to print
    int rc = avformat_alloc_output_context2(&format_, nullptr, "mp4", part.c_str());
    if (rc < 0 || !format_) fail("cannot start an MP4 file", rc);
    const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
    if (!codec) fail("FFmpeg on this machine has no libx264 encoder (H.264)", 0);
    stream_ = avformat_new_stream(format_, nullptr);
    codec_ = avcodec_alloc_context3(codec);
    if (!stream_ || !codec_) fail("out of memory", 0);
    codec_->width = w;
    codec_->height = h;
    codec_->pix_fmt = AV_PIX_FMT_YUV420P;
    codec_->framerate = av_d2q(fps, 100000);
    codec_->time_base = av_inv_q(codec_->framerate);
    codec_->gop_size = 50;
    codec_->thread_count = 1;
    if (format_->oformat->flags & AVFMT_GLOBALHEADER) codec_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    av_opt_set(codec_->priv_data, "preset", "veryfast", 0);
    av_opt_set(codec_->priv_data, "crf", "20", 0);
    if ((rc = avcodec_open2(codec_, codec, nullptr)) < 0) fail("cannot open the H.264 encoder", rc);
    if ((rc = avcodec_parameters_from_context(stream_->codecpar, codec_)) < 0)
      fail("cannot set the stream's parameters", rc);
    stream_->time_base = codec_->time_base;
    stream_->avg_frame_rate = codec_->framerate;
    if ((rc = avio_open(&format_->pb, part.c_str(), AVIO_FLAG_WRITE)) < 0)
      fail("cannot write the file", rc);
    if ((rc = avformat_write_header(format_, nullptr)) < 0) fail("cannot write the header", rc);
    frame_ = av_frame_alloc();
    packet_ = av_packet_alloc();
    if (!frame_ || !packet_) fail("out of memory", 0);
    frame_->format = AV_PIX_FMT_YUV420P;
    frame_->width = w;
    frame_->height = h;
    if ((rc = av_frame_get_buffer(frame_, 0)) < 0) fail("out of memory", rc);
    sws_ = sws_getContext(w, h, AV_PIX_FMT_RGB24, w, h, AV_PIX_FMT_YUV420P,
                          SWS_BILINEAR | SWS_ACCURATE_RND, nullptr, nullptr, nullptr);
    if (!sws_) fail("cannot convert RGB to YUV", 0);
  }
  ~Mp4Writer() override { release(); }

  void add(const Image& img) override {
    int rc = av_frame_make_writable(frame_);
    if (rc < 0) throw Error(fmt::format("{}: {}", path, av_error(rc)));
    const uint8_t* src[1] = {img.pixels.data()};
    const int stride[1] = {3 * img.width};
    sws_scale(sws_, src, stride, 0, img.height, frame_->data, frame_->linesize);
    frame_->pts = frames;
    encode(frame_);
  }

  void finish() override {
    encode(nullptr);  // drains the encoder
    int rc = av_write_trailer(format_);
    if (rc < 0) throw Error(fmt::format("{}: cannot finish the MP4 file: {}", path, av_error(rc)));
    release();
  }

 private:
  void encode(AVFrame* f) {
    int rc = avcodec_send_frame(codec_, f);
    while (rc >= 0) {
      rc = avcodec_receive_packet(codec_, packet_);
      if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
      if (rc < 0) break;
      av_packet_rescale_ts(packet_, codec_->time_base, stream_->time_base);
      packet_->stream_index = stream_->index;
      rc = av_interleaved_write_frame(format_, packet_);
    }
    throw Error(fmt::format("{}: cannot encode frame {}: {}", path, frames, av_error(rc)));
  }

  void release() {
    if (sws_) sws_freeContext(sws_);
    av_packet_free(&packet_);
    av_frame_free(&frame_);
    avcodec_free_context(&codec_);
    if (format_ && format_->pb) avio_closep(&format_->pb);
    avformat_free_context(format_);
    sws_ = nullptr;
    format_ = nullptr;
  }

  AVFormatContext* format_ = nullptr;
  AVStream* stream_ = nullptr;
  AVCodecContext* codec_ = nullptr;
  AVFrame* frame_ = nullptr;
  AVPacket* packet_ = nullptr;
  SwsContext* sws_ = nullptr;
};
#endif

#ifdef ADVAT_HAVE_GIF
// Each frame carries its own 256-colour map: the exact colours when a frame has at most 256
// (flat pictures such as the grid world's), else a fixed 6 x 7 x 6 cube.
class GifWriter : public VideoWriter::Impl {
 public:
  GifWriter(int w, int h, double fps, const std::string& part, const std::string& path)
      : path_(path), delay_(std::max(1, int(std::lround(100 / fps)))) {
    // Opened here rather than by EGifOpenFileName, which makes files only their owner reads.
    const int fd = ::open(part.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
    if (fd < 0)
      throw Error(fmt::format("{}: cannot write the file: {}", path, std::strerror(errno)));
    int err = 0;
    gif_ = EGifOpenFileHandle(fd, &err);
    if (!gif_) {
      ::close(fd);
      throw Error(fmt::format("{}: cannot write the file: {}", path, GifErrorString(err)));
    }
    EGifSetGifVersion(gif_, true);
    static const GifByteType kLoop[3] = {1, 0, 0};  // repeat forever
    if (EGifPutScreenDesc(gif_, w, h, 8, 0, nullptr) == GIF_ERROR ||
        EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
        EGifPutExtensionBlock(gif_, 11, "NETSCAPE2.0") == GIF_ERROR ||
        EGifPutExtensionBlock(gif_, 3, kLoop) == GIF_ERROR ||
        EGifPutExtensionTrailer(gif_) == GIF_ERROR)
      fail("cannot write the header");
    indices_.resize(size_t(w) * h);
  }
  ~GifWriter() override {
    if (gif_) EGifCloseFile(gif_, nullptr);
  }

  void add(const Image& img) override {
    std::vector<GifColorType> colors = palette(img);
    GraphicsControlBlock gcb{};
    gcb.DisposalMode = DISPOSE_DO_NOT;
    gcb.DelayTime = delay_;
    gcb.TransparentColor = NO_TRANSPARENT_COLOR;
    GifByteType ext[4];
    const size_t n = EGifGCBToExtension(&gcb, ext);
    ColorMapObject* map = GifMakeMapObject(256, colors.data());
    const bool ok = map &&
                    EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, int(n), ext) != GIF_ERROR &&
                    EGifPutImageDesc(gif_, 0, 0, img.width, img.height, false, map) != GIF_ERROR;
    GifFreeMapObject(map);
    if (!ok) fail("cannot write a frame");
    for (int y = 0; y < img.height; ++y)
      if (EGifPutLine(gif_, &indices_[size_t(y) * img.width], img.width) == GIF_ERROR)
        fail("cannot write a frame");
  }

  void finish() override {
    int err = 0;
    const int rc = EGifCloseFile(gif_, &err);
    gif_ = nullptr;
    if (rc == GIF_ERROR)
      throw Error(fmt::format("{}: cannot finish the GIF file: {}", path_, GifErrorString(err)));
  }

 private:
  [[noreturn]] void fail(const char* what) {
    throw Error(fmt::format("{}: {}: {}", path_, what, GifErrorString(gif_->Error)));
  }

  // Fills indices_ with img's pixels as palette entries and returns the palette.
  std::vector<GifColorType> palette(const Image& img) {
    std::vector<GifColorType> colors(256);
    std::unordered_map<uint32_t, uint8_t> exact;
    const size_t n = size_t(img.width) * img.height;
    for (size_t i = 0; i < n && exact.size() <= 256; ++i) {
      const uint8_t* p = &img.pixels[3 * i];
      const uint32_t key = uint32_t(p[0]) << 16 | uint32_t(p[1]) << 8 | p[2];
      auto [it, added] = exact.emplace(key, uint8_t(exact.size()));
      if (added && exact.size() <= 256) colors[it->second] = {p[0], p[1], p[2]};
      indices_[i] = it->second;
    }
    if (exact.size() <= 256) return colors;
    auto level = [](uint8_t v, int levels) { return (v * (levels - 1) + 127) / 255; };
    for (int r = 0; r < 6; ++r)
      for (int g = 0; g < 7; ++g)
        for (int b = 0; b < 6; ++b)
          colors[(r * 7 + g) * 6 + b] = {uint8_t(r * 51), uint8_t(g * 255 / 6), uint8_t(b * 51)};
    for (size_t i = 0; i < n; ++i) {
      const uint8_t* p = &img.pixels[3 * i];
      indices_[i] = uint8_t((level(p[0], 6) * 7 + level(p[1], 7)) * 6 + level(p[2], 6));
    }
    return colors;
  }

  std::string path_;
  int delay_;  // hundredths of a second per frame
  GifFileType* gif_ = nullptr;
  std::vector<GifByteType> indices_;
};
#endif

}  // namespace

bool video_support(const std::string& extension) {
#ifdef ADVAT_HAVE_FFMPEG
  if (extension == ".mp4") return true;
#endif
#ifdef ADVAT_HAVE_GIF
  if (extension == ".gif") return true;
#endif
  return false;
}

void check_video_path(const std::string& path) {
  const std::string ext = extension_of(path);
  if (ext != ".mp4" && ext != ".gif")
    throw Error(fmt::format("{}: unknown video format '{}'; expected .mp4 or .gif", path, ext));
  if (!video_support(ext))
    throw Error(
        fmt::format("{}: advat was built without video support for {} ({})", path, ext,
                    ext == ".mp4" ? "FFmpeg's libavformat, libavcodec, libswscale" : "giflib"));
}

VideoWriter::VideoWriter() = default;

VideoWriter::~VideoWriter() {
  if (!impl_) return;
  const std::string part = impl_->part;
  impl_.reset();
  std::error_code ec;
  fs::remove(part, ec);
}

void VideoWriter::open(const std::string& path, int width, int height, double fps) {
  if (impl_) throw Error(fmt::format("{}: a video is open already ({})", path, impl_->path));
  check_video_path(path);
  const std::string ext = extension_of(path);
  if (width < 2 || height < 2 || width > 8192 || height > 8192)
    throw Error(
        fmt::format("{}: a {}x{} video; expected 2 to 8192 pixels a side", path, width, height));
  if (ext == ".mp4" && (width % 2 || height % 2))
    throw Error(fmt::format("{}: a {}x{} MP4; H.264 needs even sizes", path, width, height));
  if (!(fps > 0 && fps <= 1000))
    throw Error(
        fmt::format("{}: {} frames per second; expected more than 0, up to 1000", path, fps));
  const fs::path p(path);
  const std::string part = (p.parent_path() / ("." + p.filename().string() + ".part")).string();
  std::unique_ptr<Impl> impl;
  try {
#ifdef ADVAT_HAVE_FFMPEG
    if (ext == ".mp4") impl = std::make_unique<Mp4Writer>(width, height, fps, part, path);
#endif
#ifdef ADVAT_HAVE_GIF
    if (ext == ".gif") impl = std::make_unique<GifWriter>(width, height, fps, part, path);
#endif
  } catch (const Error&) {
    std::error_code ec;
    fs::remove(part, ec);
    throw;
  }
  if (!impl) throw Error(fmt::format("{}: advat was built without video support", path));
  impl->path = path;
  impl->part = part;
  impl->width = width;
  impl->height = height;
  impl_ = std::move(impl);
}

void VideoWriter::add(const Image& frame) {
  if (!impl_) throw Error("VideoWriter::add: no video is open");
  if (frame.width != impl_->width || frame.height != impl_->height)
    throw Error(fmt::format("{}: frame {} is {}x{}, the video {}x{}", impl_->path, impl_->frames,
                            frame.width, frame.height, impl_->width, impl_->height));
  impl_->add(frame);
  ++impl_->frames;
}

int VideoWriter::close() {
  if (!impl_) return 0;
  impl_->finish();
  const int n = impl_->frames;
  std::error_code ec;
  fs::rename(impl_->part, impl_->path, ec);
  if (ec) throw Error(fmt::format("{}: cannot write the file: {}", impl_->path, ec.message()));
  impl_.reset();
  return n;
}

int VideoWriter::frames() const { return impl_ ? impl_->frames : 0; }

}  // namespace advat::lab
