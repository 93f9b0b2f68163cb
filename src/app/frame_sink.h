// Where render --frames puts its frames: PNG files or a video, written on other threads while the
// next frames draw.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "app/video_writer.h"
#include "gpu/pixels.h"

namespace phong {

class FrameSink {
 public:
  // Told, on a writing thread, of each frame once it is written.
  using Written = std::function<void(int index)>;

  virtual ~FrameSink();
  FrameSink(const FrameSink&) = delete;
  FrameSink& operator=(const FrameSink&) = delete;

  // Hands over frame `index` (frames come in order); waits while the queue is full. False once
  // writing has failed (finish() says why).
  bool add(int index, Pixels frame);
  // Waits for every frame handed over and closes the output; false, with `error`, when one failed.
  bool finish(std::string& error);

 protected:
  FrameSink(int threads, size_t capacity, Written written);
  // Starts the writing threads; the last call of a derived class's constructor.
  void start();
  // Drops what is queued and waits for the threads; the first call of a derived destructor.
  void stop();
  // Writes one frame, on a writing thread.
  virtual bool write(int index, const Pixels& frame, std::string& error) = 0;
  // Closes the output after the last frame, on the finishing thread.
  virtual bool close(std::string& error) = 0;

 private:
  void work();

  int threads_;
  size_t capacity_;
  Written written_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<int, Pixels>> queue_;
  int busy_ = 0;
  bool closing_ = false, failed_ = false;
  std::string error_;
  std::vector<std::thread> workers_;
};

// Frames as PNG files named by `pattern` (one %d conversion), fast compression, `threads` at once.
std::unique_ptr<FrameSink> pngSequence(const std::string& pattern, int threads,
                                       FrameSink::Written written);
// Frames encoded by `writer`, on one thread (the encoder has threads of its own).
std::unique_ptr<FrameSink> videoSink(std::unique_ptr<VideoWriter> writer,
                                     FrameSink::Written written);

}  // namespace phong
