// Frames encoded into a video file with FFmpeg's libraries: MP4 (H.264), WebM (VP9) or GIF.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "gpu/pixels.h"

namespace phong {

enum class VideoFormat { Mp4, WebM, Gif };

// The format a file name asks for by its extension (any letter case); nothing for any other.
std::optional<VideoFormat> videoFormatOf(const std::filesystem::path& path);
const char* videoFormatName(VideoFormat format);  // "MP4", "WebM", "GIF"

// The range of --quality (a CRF: lower is better) for a format, and its default; GIF takes none.
struct QualityRange {
  double lowest = 0, highest = 0, standard = 0;
};
std::optional<QualityRange> qualityRange(VideoFormat format);

struct VideoSettings {
  VideoFormat format = VideoFormat::Mp4;
  int width = 0, height = 0;
  int fpsNum = 25, fpsDen = 1;    // frames per second, as a fraction
  std::optional<double> quality;  // the format's CRF; its default when not given
};

// Writes `path.part` while frames come and renames it to `path` when finish() succeeds; a writer
// destroyed before that removes the partial file.
class VideoWriter {
 public:
  // Nothing, with `error` saying why (no encoder, an odd size for 4:2:0, an unwritable path).
  static std::unique_ptr<VideoWriter> open(const std::filesystem::path& path,
                                           const VideoSettings& settings, std::string& error);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Encodes the next frame (width x height, top row first).
  bool write(const Pixels& frame, std::string& error);
  // Flushes the encoder, writes the index and puts the file in its place.
  bool finish(std::string& error);

  struct Impl;

 private:
  explicit VideoWriter(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace phong
