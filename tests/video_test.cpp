// render --frames into MP4, WebM and GIF: what was written, decoded again with libavformat; and
// bad names and paths, which leave no file behind.
#include <gtest/gtest.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "gpu/pixels.h"
#include "support.h"

namespace {

namespace fs = std::filesystem;
using phong::test::CommandResult;
using phong::test::runCommand;
using phong::test::shellQuote;
using phong::test::TempDir;

constexpr const char* kSize = "160x120";

CommandResult runPhong(const std::string& args) {
  return runCommand("timeout -k 5 120 " + shellQuote(PHONG_BINARY) + " " + args);
}

struct Decoded {
  std::string codec, pixelFormat, error;
  int width = 0, height = 0;
  double frameRate = 0;               // the stream's average frame rate
  std::vector<double> times;          // each frame's presentation time, seconds
  std::vector<phong::Pixels> frames;  // RGBA, top row first
};

// Every frame of the file's video stream, converted to RGBA as a player shows it (limited-range
// YUV by the stream's matrix).
Decoded decode(const fs::path& path) {
  Decoded d;
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.string().c_str(), nullptr, nullptr) < 0) {
    d.error = "cannot open " + path.string();
    return d;
  }
  avformat_find_stream_info(format, nullptr);
  const AVCodec* codec = nullptr;
  const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  AVCodecContext* decoder = index >= 0 ? avcodec_alloc_context3(codec) : nullptr;
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  SwsContext* scaler = nullptr;
  if (decoder == nullptr ||
      avcodec_parameters_to_context(decoder, format->streams[index]->codecpar) < 0 ||
      avcodec_open2(decoder, codec, nullptr) < 0) {
    d.error = "no video stream that decodes in " + path.string();
  } else {
    const AVStream* stream = format->streams[index];
    d.codec = codec->name;
    d.width = decoder->width;
    d.height = decoder->height;
    d.frameRate = av_q2d(stream->avg_frame_rate);
    auto receive = [&] {
      while (avcodec_receive_frame(decoder, frame) >= 0) {
        d.pixelFormat = av_get_pix_fmt_name(static_cast<AVPixelFormat>(frame->format));
        d.times.push_back(static_cast<double>(frame->best_effort_timestamp) *
                          av_q2d(stream->time_base));
        scaler = sws_getCachedContext(
            scaler, frame->width, frame->height, static_cast<AVPixelFormat>(frame->format),
            frame->width, frame->height, AV_PIX_FMT_RGBA,
            SWS_BICUBIC | SWS_FULL_CHR_H_INT | SWS_ACCURATE_RND, nullptr, nullptr, nullptr);
        if (frame->colorspace == AVCOL_SPC_BT709) {
          const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
          sws_setColorspaceDetails(scaler, bt709, frame->color_range == AVCOL_RANGE_JPEG, bt709, 1,
                                   0, 1 << 16, 1 << 16);
        }
        phong::Pixels p;
        p.width = frame->width;
        p.height = frame->height;
        p.rgba.resize(static_cast<size_t>(p.width) * static_cast<size_t>(p.height) * 4);
        uint8_t* planes[] = {p.rgba.data()};
        const int stride[] = {p.width * 4};
        sws_scale(scaler, frame->data, frame->linesize, 0, frame->height, planes, stride);
        d.frames.push_back(std::move(p));
        av_frame_unref(frame);
      }
    };
    while (av_read_frame(format, packet) >= 0) {
      if (packet->stream_index == index) avcodec_send_packet(decoder, packet);
      av_packet_unref(packet);
      receive();
    }
    avcodec_send_packet(decoder, nullptr);
    receive();
  }
  sws_freeContext(scaler);
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&decoder);
  avformat_close_input(&format);
  return d;
}

double psnr(const phong::Pixels& a, const phong::Pixels& b) {
  double sum = 0;
  size_t n = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    const double e = double(a.rgba[i]) - double(b.rgba[i]);
    sum += e * e;
    ++n;
  }
  return sum == 0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / (sum / double(n)));
}

phong::Pixels renderStill(const TempDir& dir, double t, const std::string& size = kSize) {
  const fs::path png = dir / "still.png";
  const CommandResult r = runPhong("render --size " + size + " --time " + std::to_string(t) +
                                   " -o " + shellQuote(png.string()));
  EXPECT_EQ(r.exitCode, 0) << r.output;
  std::string error;
  return phong::readPng(png, error);
}

// The file's top-level boxes in order (an MP4 is a list of size + type boxes).
std::vector<std::string> topLevelBoxes(const fs::path& path) {
  const std::string bytes = phong::test::readFile(path);
  std::vector<std::string> boxes;
  for (size_t at = 0; at + 8 <= bytes.size();) {
    uint64_t size = 0;
    for (int i = 0; i < 4; ++i) size = size << 8 | static_cast<uint8_t>(bytes[at + size_t(i)]);
    boxes.push_back(bytes.substr(at + 4, 4));
    if (size < 8) break;  // 0 (to the end) or 1 (64-bit size): not written by phong's muxers
    at += size;
  }
  return boxes;
}

void expectEvenlySpaced(const Decoded& d, double from, double step) {
  for (size_t i = 0; i < d.times.size(); ++i)
    EXPECT_NEAR(d.times[i], from + step * double(i), 1e-3) << "frame " << i;
}

// 320x240: at 160x120 the default scene has so much detail per pixel that 4:2:0 colour alone
// costs about 36 dB.
TEST(VideoOutput, Mp4IsH264WithItsIndexFirstAndMatchesTheStillFrame) {
  TempDir dir;
  const fs::path mp4 = dir / "lights.mp4";
  const CommandResult r =
      runPhong("render --frames 0:1:0.04 --size 320x240 -o " + shellQuote(mp4.string()));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_FALSE(fs::exists(mp4.string() + ".part"));
  const Decoded d = decode(mp4);
  ASSERT_TRUE(d.error.empty()) << d.error;
  EXPECT_EQ(d.codec, "h264");
  EXPECT_EQ(d.pixelFormat, "yuv420p");
  EXPECT_EQ(d.width, 320);
  EXPECT_EQ(d.height, 240);
  EXPECT_NEAR(d.frameRate, 25.0, 1e-6);
  ASSERT_EQ(d.frames.size(), 26u);
  expectEvenlySpaced(d, 0, 0.04);
  const std::vector<std::string> boxes = topLevelBoxes(mp4);
  const auto moov = std::find(boxes.begin(), boxes.end(), "moov");
  const auto mdat = std::find(boxes.begin(), boxes.end(), "mdat");
  ASSERT_TRUE(moov != boxes.end() && mdat != boxes.end());
  EXPECT_LT(moov, mdat) << "the index (moov) comes before the frames (mdat): +faststart";

  const phong::Pixels still = renderStill(dir, 1.0, "320x240");
  ASSERT_EQ(still.width, 320);
  const double db = psnr(d.frames.back(), still);
  EXPECT_GE(db, 35.0) << "the frame at t = 1.0 against render --time 1.0";
  // The frames differ over time (the lights move): the first is not the last.
  EXPECT_LT(psnr(d.frames.front(), still), db);
}

TEST(VideoOutput, WebmIsVp9AtTheFpsAsked) {
  TempDir dir;
  const fs::path webm = dir / "lights.webm";
  const CommandResult r = runPhong(std::string("render --frames 0.5:1.5 --fps 10 --size ") + kSize +
                                   " -o " + shellQuote(webm.string()));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const Decoded d = decode(webm);
  ASSERT_TRUE(d.error.empty()) << d.error;
  EXPECT_EQ(d.codec.substr(0, 3), "vp9") << d.codec;  // vp9 or libvpx-vp9
  EXPECT_EQ(d.width, 160);
  EXPECT_EQ(d.height, 120);
  EXPECT_NEAR(d.frameRate, 10.0, 1e-6);
  ASSERT_EQ(d.frames.size(), 11u);
  expectEvenlySpaced(d, 0, 0.1);
  EXPECT_GE(psnr(d.frames.back(), renderStill(dir, 1.5)), 30.0);
}

// The GIF's global colour table (GIF89a: a 13-byte header, then 3 bytes per colour).
std::vector<std::array<int, 3>> gifPalette(const fs::path& path) {
  const std::string b = phong::test::readFile(path);
  std::vector<std::array<int, 3>> colours;
  if (b.size() < 13 || b.compare(0, 6, "GIF89a") != 0 || !(b[10] & 0x80)) return colours;
  const size_t n = size_t(2) << (b[10] & 7);
  for (size_t i = 0; i < n && 13 + 3 * i + 2 < b.size(); ++i)
    colours.push_back({uint8_t(b[13 + 3 * i]), uint8_t(b[14 + 3 * i]), uint8_t(b[15 + 3 * i])});
  return colours;
}

TEST(VideoOutput, GifFrameIsTheStillFrameInItsPalette) {
  TempDir dir;
  const fs::path gif = dir / "lights.gif";
  const CommandResult r = runPhong(std::string("render --frames 0:1:0.1 --size ") + kSize + " -o " +
                                   shellQuote(gif.string()));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const Decoded d = decode(gif);
  ASSERT_TRUE(d.error.empty()) << d.error;
  EXPECT_EQ(d.codec, "gif");
  EXPECT_EQ(d.width, 160);
  EXPECT_EQ(d.height, 120);
  ASSERT_EQ(d.frames.size(), 11u);
  expectEvenlySpaced(d, 0, 0.1);
  const std::vector<std::array<int, 3>> palette = gifPalette(gif);
  ASSERT_GE(palette.size(), 16u) << "a palette of its own, not a few fixed colours";

  // Each pixel is the palette colour nearest the frame's colour: its error is the palette's.
  const phong::Pixels still = renderStill(dir, 1.0);
  const phong::Pixels& got = d.frames.back();
  ASSERT_EQ(still.rgba.size(), got.rgba.size());
  int worse = 0;
  double error = 0, paletteError = 0;
  for (size_t i = 0; i < still.rgba.size(); i += 4) {
    int nearest = 1 << 30;
    for (const auto& c : palette) {
      int e = 0;
      for (int k = 0; k < 3; ++k)
        e +=
            (c[size_t(k)] - still.rgba[i + size_t(k)]) * (c[size_t(k)] - still.rgba[i + size_t(k)]);
      nearest = std::min(nearest, e);
    }
    int e = 0;
    for (int k = 0; k < 3; ++k)
      e += (got.rgba[i + size_t(k)] - still.rgba[i + size_t(k)]) *
           (got.rgba[i + size_t(k)] - still.rgba[i + size_t(k)]);
    worse += e > nearest;
    error += e;
    paletteError += nearest;
  }
  EXPECT_EQ(worse, 0) << "pixels further from the frame than the palette's nearest colour";
  EXPECT_LE(error, paletteError);
  EXPECT_GT(psnr(got, still), 25.0);
}

TEST(VideoOutput, BadNamesAndPathsLeaveNoFile) {
  TempDir dir;
  phong::test::writeFile(dir / "a_file", "not a folder");
  struct Case {
    std::string args, message;
    fs::path file;
  };
  const std::string frames = std::string(" --frames 0:0.2:0.1 --size ") + kSize + " -o ";
  for (const Case& c : std::vector<Case>{
           {frames + shellQuote((dir / "clip.avi").string()), "must be a video", dir / "clip.avi"},
           {frames + shellQuote((dir / "a_file" / "clip.mp4").string()), "cannot write",
            dir / "a_file" / "clip.mp4"},
           {frames + shellQuote((dir / "f%02d.mp4").string()), "pattern of PNG frames",
            dir / "f00.mp4"},
           {" --size 160x120 -o " + shellQuote((dir / "one.mp4").string()), "give --frames",
            dir / "one.mp4"},
           {frames + shellQuote((dir / "q.mp4").string()) + " --quality 60", "bad --quality 60",
            dir / "q.mp4"},
           {frames + shellQuote((dir / "q.gif").string()) + " --quality 20", "--quality is for",
            dir / "q.gif"},
           {" --frames 0:0.2:0.1 --size 161x120 -o " + shellQuote((dir / "odd.mp4").string()),
            "even width and height", dir / "odd.mp4"},
           {" --frames 0:0.2:0.1 --fps 20 --size 160x120 -o " +
                shellQuote((dir / "fps.mp4").string()),
            "with --fps", dir / "fps.mp4"},
       }) {
    const CommandResult r = runPhong("render" + c.args);
    EXPECT_EQ(r.exitCode, 1) << c.args << "\n" << r.output;
    EXPECT_TRUE(r.has(c.message)) << c.args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(c.file)) << c.file;
    EXPECT_FALSE(fs::exists(c.file.string() + ".part")) << c.file;
  }
  // A scene that does not load: exit 2, and the video begun is removed.
  const fs::path mp4 = dir / "none.mp4";
  const CommandResult r = runPhong("render " + shellQuote((dir / "missing" / "SM.txt").string()) +
                                   frames + shellQuote(mp4.string()));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_FALSE(fs::exists(mp4));
  EXPECT_FALSE(fs::exists(mp4.string() + ".part"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1)
      << "only a_file is left";
}

// Ctrl-C half way: exit 130, and the video begun is removed.
TEST(VideoOutput, InterruptedLeavesNoFile) {
  TempDir dir;
  const fs::path mp4 = dir / "long.mp4", log = dir / "log";
  const std::string script =
      shellQuote(PHONG_BINARY) + " render --frames 0:40:0.04 --size 160x120 -o " +
      shellQuote(mp4.string()) + " > " + shellQuote(log.string()) +
      " 2>&1 & pid=$!; for i in $(seq 600); do grep -q 'frame 3/' " + shellQuote(log.string()) +
      " && break; sleep 0.1; done; kill -INT $pid; wait $pid; echo rc=$?";
  const CommandResult r = runCommand("timeout -k 5 120 sh -c " + shellQuote(script));
  const std::string output = phong::test::readFile(log);
  EXPECT_NE(output.find("frame 3/"), std::string::npos) << output;
  EXPECT_TRUE(r.has("rc=130")) << r.output << output;
  EXPECT_NE(output.find("interrupted after"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(mp4));
  EXPECT_FALSE(fs::exists(mp4.string() + ".part"));
}

}  // namespace
