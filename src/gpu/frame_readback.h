// Frames read back through pixel buffer objects, so that the next frame draws while one is copied.
#pragma once

#include <deque>
#include <optional>
#include <vector>

#include "gpu/gl.h"
#include "gpu/pixels.h"

namespace phong {

// A ring of `depth` pixel pack buffers. start() begins reading the bound framebuffer into the
// next free buffer and returns nothing until every buffer is busy; from then on it first takes
// the oldest frame out. Make, use and destroy it with its context current.
class FrameReadback {
 public:
  FrameReadback(int width, int height, int depth = 2);

  // Begins reading the frame just drawn; the oldest frame when the ring was full.
  std::optional<Pixels> start();
  // The oldest frame still being read, waited for; nothing when none is. A frame that cannot be
  // mapped comes back with no pixels.
  std::optional<Pixels> next();
  // Frames started and not yet taken.
  size_t pending() const { return pending_.size(); }

 private:
  int width_, height_;
  std::vector<gl::Buffer> buffers_;
  std::deque<size_t> pending_;  // buffer indices, oldest first
  size_t nextBuffer_ = 0;
};

}  // namespace phong
