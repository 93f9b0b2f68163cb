#include "app/video_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavfilter/avfilter.h>
#include <libavfilter/buffersink.h>
#include <libavfilter/buffersrc.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <cctype>
#include <cstdio>
#include <cstring>
#include <system_error>

namespace phong {

namespace {

// The GIF's palette is made from every frame (palettegen sees them all before paletteuse maps
// the first), and each pixel takes its nearest palette colour.
constexpr const char* kGifGraph =
    "split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse=dither=none";
// x264's preset: the one that keeps up with the frames on a 2-core machine (docs/PERFORMANCE.md).
constexpr const char* kX264Preset = "superfast";

std::string avError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

std::string lowercase(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::optional<VideoFormat> videoFormatOf(const std::filesystem::path& path) {
  const std::string ext = lowercase(path.extension().string());
  if (ext == ".mp4") return VideoFormat::Mp4;
  if (ext == ".webm") return VideoFormat::WebM;
  if (ext == ".gif") return VideoFormat::Gif;
  return std::nullopt;
}

const char* videoFormatName(VideoFormat format) {
  switch (format) {
    case VideoFormat::Mp4:
      return "MP4";
    case VideoFormat::WebM:
      return "WebM";
    case VideoFormat::Gif:
      return "GIF";
  }
  return "";
}

std::optional<QualityRange> qualityRange(VideoFormat format) {
  switch (format) {
    case VideoFormat::Mp4:
      return QualityRange{0, 51, 20};
    case VideoFormat::WebM:
      return QualityRange{0, 63, 31};
    case VideoFormat::Gif:
      return std::nullopt;
  }
  return std::nullopt;
}

struct VideoWriter::Impl {
  VideoSettings settings;
  std::filesystem::path path, partial;
  AVFormatContext* format = nullptr;
  AVCodecContext* encoder = nullptr;
  AVStream* stream = nullptr;
  SwsContext* scaler = nullptr;
  AVFilterGraph* graph = nullptr;
  AVFilterContext *source = nullptr, *sink = nullptr;
  AVFrame* frame = nullptr;   // what the encoder takes (YUV), or what the GIF graph takes (RGBA)
  AVFrame* mapped = nullptr;  // the GIF graph's output
  AVPacket* packet = nullptr;
  int64_t pts = 0;
  bool finished = false;

  ~Impl() {
    avfilter_graph_free(&graph);
    sws_freeContext(scaler);
    av_frame_free(&frame);
    av_frame_free(&mapped);
    av_packet_free(&packet);
    avcodec_free_context(&encoder);
    if (format != nullptr) {
      if (format->pb != nullptr) avio_closep(&format->pb);
      avformat_free_context(format);
    }
    if (!finished && !partial.empty()) {
      std::error_code ec;
      std::filesystem::remove(partial, ec);
    }
  }

  bool fail(std::string& error, const std::string& what, int code) {
    error = what + ": " + avError(code);
    return false;
  }

  // Every packet the encoder has ready, into the file.
  bool drain(std::string& error) {
    while (true) {
      const int r = avcodec_receive_packet(encoder, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return true;
      if (r < 0) return fail(error, "cannot encode a frame", r);
      if (packet->duration == 0) packet->duration = 1;
      av_packet_rescale_ts(packet, encoder->time_base, stream->time_base);
      packet->stream_index = stream->index;
      const int w = av_interleaved_write_frame(format, packet);
      if (w < 0) return fail(error, "cannot write '" + path.string() + "'", w);
    }
  }

  bool encode(AVFrame* f, std::string& error) {
    const int r = avcodec_send_frame(encoder, f);
    if (r < 0) return fail(error, "cannot encode a frame", r);
    return drain(error);
  }

  // Every frame the GIF graph has mapped to its palette, encoded.
  bool encodeMapped(std::string& error) {
    while (true) {
      const int r = av_buffersink_get_frame(sink, mapped);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return true;
      if (r < 0) return fail(error, "cannot make the GIF's palette", r);
      const bool ok = encode(mapped, error);
      av_frame_unref(mapped);
      if (!ok) return false;
    }
  }

  bool openGifGraph(std::string& error) {
    graph = avfilter_graph_alloc();
    if (graph == nullptr) return fail(error, "cannot make the GIF's palette", AVERROR(ENOMEM));
    char args[160];
    std::snprintf(args, sizeof args, "video_size=%dx%d:pix_fmt=%d:time_base=%d/%d:pixel_aspect=1/1",
                  settings.width, settings.height, static_cast<int>(AV_PIX_FMT_RGBA),
                  settings.fpsDen, settings.fpsNum);
    int r = avfilter_graph_create_filter(&source, avfilter_get_by_name("buffer"), "in", args,
                                         nullptr, graph);
    if (r >= 0)
      r = avfilter_graph_create_filter(&sink, avfilter_get_by_name("buffersink"), "out", nullptr,
                                       nullptr, graph);
    if (r < 0) return fail(error, "cannot make the GIF's palette", r);
    AVFilterInOut* outputs = avfilter_inout_alloc();
    AVFilterInOut* inputs = avfilter_inout_alloc();
    if (outputs != nullptr && inputs != nullptr) {
      outputs->name = av_strdup("in");
      outputs->filter_ctx = source;
      inputs->name = av_strdup("out");
      inputs->filter_ctx = sink;
      r = avfilter_graph_parse_ptr(graph, kGifGraph, &inputs, &outputs, nullptr);
      if (r >= 0) r = avfilter_graph_config(graph, nullptr);
    } else {
      r = AVERROR(ENOMEM);
    }
    avfilter_inout_free(&inputs);
    avfilter_inout_free(&outputs);
    if (r < 0) return fail(error, "cannot make the GIF's palette", r);
    mapped = av_frame_alloc();
    return mapped != nullptr || fail(error, "cannot make the GIF's palette", AVERROR(ENOMEM));
  }

  bool openEncoder(std::string& error) {
    const VideoFormat f = settings.format;
    const AVCodec* codec = f == VideoFormat::Mp4    ? avcodec_find_encoder_by_name("libx264")
                           : f == VideoFormat::WebM ? avcodec_find_encoder_by_name("libvpx-vp9")
                                                    : avcodec_find_encoder(AV_CODEC_ID_GIF);
    if (codec == nullptr) {
      error = std::string("this FFmpeg has no ") +
              (f == VideoFormat::Mp4    ? "H.264 (libx264)"
               : f == VideoFormat::WebM ? "VP9 (libvpx)"
                                        : "GIF") +
              " encoder";
      return false;
    }
    encoder = avcodec_alloc_context3(codec);
    if (encoder == nullptr) return fail(error, "cannot make the encoder", AVERROR(ENOMEM));
    encoder->width = settings.width;
    encoder->height = settings.height;
    encoder->time_base = AVRational{settings.fpsDen, settings.fpsNum};
    encoder->framerate = AVRational{settings.fpsNum, settings.fpsDen};
    encoder->sample_aspect_ratio = AVRational{1, 1};
    encoder->thread_count = 0;  // as many as the machine has
    if (format->oformat->flags & AVFMT_GLOBALHEADER) encoder->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    char crf[32];
    std::snprintf(crf, sizeof crf, "%g", settings.quality.value_or(0));
    if (f == VideoFormat::Gif) {
      encoder->pix_fmt = AV_PIX_FMT_PAL8;
    } else {
      encoder->pix_fmt = AV_PIX_FMT_YUV420P;
      encoder->color_range = AVCOL_RANGE_MPEG;
      encoder->colorspace = AVCOL_SPC_BT709;
      encoder->color_primaries = AVCOL_PRI_BT709;
      encoder->color_trc = AVCOL_TRC_BT709;
      encoder->gop_size = 2 * settings.fpsNum / settings.fpsDen + 1;  // a key frame every 2 s
      av_opt_set(encoder->priv_data, "crf", crf, 0);
      if (f == VideoFormat::Mp4) {
        av_opt_set(encoder->priv_data, "preset", kX264Preset, 0);
      } else {
        encoder->bit_rate = 0;  // constant quality
        av_opt_set(encoder->priv_data, "deadline", "realtime", 0);
        av_opt_set(encoder->priv_data, "cpu-used", "8", 0);
        av_opt_set(encoder->priv_data, "row-mt", "1", 0);
      }
    }
    int r = avcodec_open2(encoder, codec, nullptr);
    if (r < 0) return fail(error, std::string("cannot open the ") + codec->name + " encoder", r);
    stream = avformat_new_stream(format, nullptr);
    if (stream == nullptr) return fail(error, "cannot make the video stream", AVERROR(ENOMEM));
    stream->time_base = encoder->time_base;
    stream->avg_frame_rate = encoder->framerate;
    r = avcodec_parameters_from_context(stream->codecpar, encoder);
    if (r < 0) return fail(error, "cannot make the video stream", r);
    packet = av_packet_alloc();
    frame = av_frame_alloc();
    if (packet == nullptr || frame == nullptr)
      return fail(error, "cannot make the encoder", AVERROR(ENOMEM));
    frame->format = f == VideoFormat::Gif ? AV_PIX_FMT_RGBA : AV_PIX_FMT_YUV420P;
    frame->width = settings.width;
    frame->height = settings.height;
    r = av_frame_get_buffer(frame, 0);
    if (r < 0) return fail(error, "cannot make the encoder", r);
    if (f == VideoFormat::Gif) return openGifGraph(error);
    scaler = sws_getContext(settings.width, settings.height, AV_PIX_FMT_RGBA, settings.width,
                            settings.height, AV_PIX_FMT_YUV420P, SWS_BICUBIC | SWS_ACCURATE_RND,
                            nullptr, nullptr, nullptr);
    if (scaler == nullptr) return fail(error, "cannot convert RGBA to YUV", AVERROR(EINVAL));
    // Full-range RGB into BT.709 limited-range YUV, as the stream says.
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(scaler, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
    return true;
  }
};

VideoWriter::VideoWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
VideoWriter::~VideoWriter() = default;

std::unique_ptr<VideoWriter> VideoWriter::open(const std::filesystem::path& path,
                                               const VideoSettings& settings, std::string& error) {
  av_log_set_level(AV_LOG_ERROR);
  if (settings.format != VideoFormat::Gif &&
      (settings.width % 2 != 0 || settings.height % 2 != 0)) {
    error = std::string(videoFormatName(settings.format)) +
            " needs an even width and height (4:2:0 colour), not " +
            std::to_string(settings.width) + "x" + std::to_string(settings.height);
    return nullptr;
  }
  auto impl = std::make_unique<Impl>();
  impl->settings = settings;
  impl->path = path;
  const std::filesystem::path partial = path.string() + ".part";
  const char* muxer = settings.format == VideoFormat::Mp4    ? "mp4"
                      : settings.format == VideoFormat::WebM ? "webm"
                                                             : "gif";
  int r = avformat_alloc_output_context2(&impl->format, nullptr, muxer, partial.string().c_str());
  if (r < 0 || impl->format == nullptr) {
    impl->fail(error, std::string("cannot write ") + muxer, r < 0 ? r : AVERROR(ENOMEM));
    return nullptr;
  }
  if (!impl->openEncoder(error)) return nullptr;
  r = avio_open(&impl->format->pb, partial.string().c_str(), AVIO_FLAG_WRITE);
  if (r < 0) {
    impl->fail(error, "cannot write '" + path.string() + "'", r);
    return nullptr;
  }
  impl->partial = partial;  // from here on, removed unless finished
  AVDictionary* options = nullptr;
  // The index at the front, so that a browser plays it before it has all of it.
  if (settings.format == VideoFormat::Mp4) av_dict_set(&options, "movflags", "+faststart", 0);
  r = avformat_write_header(impl->format, &options);
  av_dict_free(&options);
  if (r < 0) {
    impl->fail(error, "cannot write '" + path.string() + "'", r);
    return nullptr;
  }
  return std::unique_ptr<VideoWriter>(new VideoWriter(std::move(impl)));
}

bool VideoWriter::write(const Pixels& pixels, std::string& error) {
  Impl& m = *impl_;
  if (pixels.width != m.settings.width || pixels.height != m.settings.height ||
      pixels.rgba.size() !=
          static_cast<size_t>(pixels.width) * static_cast<size_t>(pixels.height) * 4) {
    error = "a frame of the wrong size";
    return false;
  }
  int r = av_frame_make_writable(m.frame);
  if (r < 0) return m.fail(error, "cannot encode a frame", r);
  m.frame->pts = m.pts++;
  const int stride = pixels.width * 4;
  if (m.settings.format != VideoFormat::Gif) {
    const uint8_t* const planes[] = {pixels.rgba.data()};
    sws_scale(m.scaler, planes, &stride, 0, pixels.height, m.frame->data, m.frame->linesize);
    return m.encode(m.frame, error);
  }
  for (int y = 0; y < pixels.height; ++y)
    std::memcpy(m.frame->data[0] + static_cast<ptrdiff_t>(y) * m.frame->linesize[0],
                pixels.rgba.data() + static_cast<size_t>(y) * static_cast<size_t>(stride),
                static_cast<size_t>(stride));
  r = av_buffersrc_add_frame_flags(m.source, m.frame, AV_BUFFERSRC_FLAG_KEEP_REF);
  if (r < 0) return m.fail(error, "cannot make the GIF's palette", r);
  return m.encodeMapped(error);
}

bool VideoWriter::finish(std::string& error) {
  Impl& m = *impl_;
  if (m.graph != nullptr) {
    const int r = av_buffersrc_add_frame_flags(m.source, nullptr, 0);
    if (r < 0) return m.fail(error, "cannot make the GIF's palette", r);
    if (!m.encodeMapped(error)) return false;
  }
  if (!m.encode(nullptr, error)) return false;
  int r = av_write_trailer(m.format);
  if (r < 0) return m.fail(error, "cannot write '" + m.path.string() + "'", r);
  r = avio_closep(&m.format->pb);
  if (r < 0) return m.fail(error, "cannot write '" + m.path.string() + "'", r);
  std::error_code ec;
  std::filesystem::rename(m.partial, m.path, ec);
  if (ec) {
    error = "cannot write '" + m.path.string() + "': " + ec.message();
    return false;
  }
  m.finished = true;
  return true;
}

}  // namespace phong
