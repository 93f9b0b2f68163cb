#include "gpu/frame_readback.h"

#include <cstring>

namespace phong {

namespace {

size_t frameBytes(int width, int height) {
  return static_cast<size_t>(width) * static_cast<size_t>(height) * 4;
}

}  // namespace

FrameReadback::FrameReadback(int width, int height, int depth) : width_(width), height_(height) {
  for (int i = 0; i < depth; ++i) {
    gl::Buffer b = gl::Buffer::create();
    glBindBuffer(GL_PIXEL_PACK_BUFFER, b.get());
    glBufferData(GL_PIXEL_PACK_BUFFER, static_cast<GLsizeiptr>(frameBytes(width, height)), nullptr,
                 GL_STREAM_READ);
    buffers_.push_back(std::move(b));
  }
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
}

std::optional<Pixels> FrameReadback::start() {
  std::optional<Pixels> oldest;
  if (pending_.size() == buffers_.size()) oldest = next();
  glBindBuffer(GL_PIXEL_PACK_BUFFER, buffers_[nextBuffer_].get());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glFlush();
  pending_.push_back(nextBuffer_);
  nextBuffer_ = (nextBuffer_ + 1) % buffers_.size();
  return oldest;
}

std::optional<Pixels> FrameReadback::next() {
  if (pending_.empty()) return std::nullopt;
  const size_t index = pending_.front();
  pending_.pop_front();
  Pixels p;
  p.width = width_;
  p.height = height_;
  const size_t bytes = frameBytes(width_, height_), row = static_cast<size_t>(width_) * 4;
  p.rgba.resize(bytes);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, buffers_[index].get());
  const void* mapped =
      glMapBufferRange(GL_PIXEL_PACK_BUFFER, 0, static_cast<GLsizeiptr>(bytes), GL_MAP_READ_BIT);
  if (mapped == nullptr) {
    p.rgba.clear();  // a frame with no pixels, which a writer refuses
  } else {
    // GL's rows are bottom-up; the copy out turns them top first.
    const auto* src = static_cast<const uint8_t*>(mapped);
    for (int y = 0; y < height_; ++y)
      std::memcpy(p.rgba.data() + static_cast<size_t>(y) * row,
                  src + static_cast<size_t>(height_ - 1 - y) * row, row);
    glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
  }
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  return p;
}

}  // namespace phong
