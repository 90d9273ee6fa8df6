#include "advat/lab/video_testing.h"

#include <fmt/format.h>

#include "advat/error.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

namespace advat::lab {

DecodedVideo decode_video(const std::string& path) {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVFrame* frame = av_frame_alloc();
  AVPacket* packet = av_packet_alloc();
  SwsContext* sws = nullptr;
  DecodedVideo out;
  std::vector<uint8_t> rgb;
  auto cleanup = [&] {
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    avformat_close_input(&format);
  };
  auto fail = [&](const char* what) {
    cleanup();
    throw Error(fmt::format("{}: {}", path, what));
  };
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) fail("cannot open");
  if (avformat_find_stream_info(format, nullptr) < 0) fail("no stream information");
  const AVCodec* decoder = nullptr;
  const int stream = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
  if (stream < 0 || !decoder) fail("no video stream");
  codec = avcodec_alloc_context3(decoder);
  avcodec_parameters_to_context(codec, format->streams[stream]->codecpar);
  codec->thread_count = 1;
  if (avcodec_open2(codec, decoder, nullptr) < 0) fail("cannot open the decoder");
  auto take = [&] {
    while (avcodec_receive_frame(codec, frame) >= 0) {
      out.width = frame->width;
      out.height = frame->height;
      sws = sws_getCachedContext(sws, frame->width, frame->height, AVPixelFormat(frame->format),
                                 frame->width, frame->height, AV_PIX_FMT_RGB24, SWS_POINT, nullptr,
                                 nullptr, nullptr);
      rgb.assign(size_t(frame->width) * frame->height * 3, 0);
      uint8_t* dst[1] = {rgb.data()};
      const int stride[1] = {3 * frame->width};
      sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, stride);
      uint64_t h = 14695981039346656037ull;
      for (uint8_t c : rgb) h = (h ^ c) * 1099511628211ull;
      out.frame_hashes.push_back(h);
      if (out.first_rgb.empty()) out.first_rgb = rgb;
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == stream && avcodec_send_packet(codec, packet) >= 0) take();
    av_packet_unref(packet);
  }
  avcodec_send_packet(codec, nullptr);  // drains the decoder
  take();
  cleanup();
  return out;
}

}  // namespace advat::lab
