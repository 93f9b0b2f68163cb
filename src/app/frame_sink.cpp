#include "app/frame_sink.h"

#include <spng.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <system_error>

#include "app/render_cmd.h"

namespace phong {

FrameSink::FrameSink(int threads, size_t capacity, Written written)
    : threads_(threads), capacity_(capacity), written_(std::move(written)) {}

FrameSink::~FrameSink() { stop(); }

void FrameSink::stop() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
    failed_ = true;  // an unfinished sink drops what is left
  }
  changed_.notify_all();
  for (std::thread& t : workers_)
    if (t.joinable()) t.join();
  workers_.clear();
}

void FrameSink::start() {
  for (int i = 0; i < threads_; ++i) workers_.emplace_back([this] { work(); });
}

bool FrameSink::add(int index, Pixels frame) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return failed_ || queue_.size() < capacity_; });
  if (failed_) return false;
  queue_.emplace_back(index, std::move(frame));
  changed_.notify_all();
  return true;
}

bool FrameSink::finish(std::string& error) {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  for (std::thread& t : workers_) t.join();
  workers_.clear();
  if (!failed_ && !close(error_)) failed_ = true;
  if (failed_) error = error_;
  return !failed_;
}

void FrameSink::work() {
  while (true) {
    std::pair<int, Pixels> job;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return failed_ || closing_ || !queue_.empty(); });
      if (failed_ || queue_.empty()) return;
      job = std::move(queue_.front());
      queue_.pop_front();
      ++busy_;
    }
    changed_.notify_all();
    std::string error;
    const bool ok = write(job.first, job.second, error);
    {
      std::lock_guard lock(mutex_);
      --busy_;
      if (!ok && !failed_) {
        failed_ = true;
        error_ = error;
      }
    }
    changed_.notify_all();
    if (!ok) return;
    if (written_) written_(job.first);
  }
}

namespace {

// zlib's fastest level with the Sub filter: about 5x quicker than stb's default for a file about
// as small (docs/PERFORMANCE.md).
bool writeFastPng(const std::filesystem::path& path, const Pixels& pixels, std::string& error) {
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.string().c_str(), "wb"), std::fclose);
  if (!file) {
    error = "cannot write '" + path.string() + "'";
    return false;
  }
  std::unique_ptr<spng_ctx, void (*)(spng_ctx*)> ctx(spng_ctx_new(SPNG_CTX_ENCODER), spng_ctx_free);
  spng_ihdr ihdr{};
  ihdr.width = static_cast<uint32_t>(pixels.width);
  ihdr.height = static_cast<uint32_t>(pixels.height);
  ihdr.bit_depth = 8;
  ihdr.color_type = SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
  int r = ctx ? 0 : SPNG_EMEM;
  if (r == 0) r = spng_set_png_file(ctx.get(), file.get());
  if (r == 0) r = spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, 1);
  if (r == 0) r = spng_set_option(ctx.get(), SPNG_FILTER_CHOICE, SPNG_FILTER_CHOICE_SUB);
  if (r == 0) r = spng_set_ihdr(ctx.get(), &ihdr);
  if (r == 0)
    r = spng_encode_image(ctx.get(), pixels.rgba.data(), pixels.rgba.size(), SPNG_FMT_PNG,
                          SPNG_ENCODE_FINALIZE);
  const bool closed = std::fclose(file.release()) == 0;
  if (r != 0 || !closed) {
    error = "cannot write '" + path.string() + "'" +
            (r != 0 ? std::string(": ") + spng_strerror(r) : std::string());
    return false;
  }
  return true;
}


class PngSequence final : public FrameSink {
 public:
  PngSequence(std::string pattern, int threads, Written written)
      : FrameSink(threads, static_cast<size_t>(2 * threads), std::move(written)),
        pattern_(std::move(pattern)) {
    start();
  }
  ~PngSequence() override { stop(); }

 private:
  bool write(int index, const Pixels& frame, std::string& error) override {
    const std::filesystem::path path = *frameName(pattern_, index);
    std::error_code ec;
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
    return writeFastPng(path, frame, error);
  }
  bool close(std::string&) override { return true; }

  std::string pattern_;
};

class VideoSink final : public FrameSink {
 public:
  VideoSink(std::unique_ptr<VideoWriter> writer, Written written)
      : FrameSink(1, 3, std::move(written)), writer_(std::move(writer)) {
    start();
  }
  ~VideoSink() override { stop(); }

 private:
  bool write(int, const Pixels& frame, std::string& error) override {
    return writer_->write(frame, error);
  }
  bool close(std::string& error) override { return writer_->finish(error); }

  std::unique_ptr<VideoWriter> writer_;
};

}  // namespace

std::unique_ptr<FrameSink> pngSequence(const std::string& pattern, int threads,
                                       FrameSink::Written written) {
  return std::make_unique<PngSequence>(pattern, threads, std::move(written));
}

std::unique_ptr<FrameSink> videoSink(std::unique_ptr<VideoWriter> writer,
                                     FrameSink::Written written) {
  return std::make_unique<VideoSink>(std::move(writer), std::move(written));
}

}  // namespace phong
