// A desktop window with an OpenGL ES 3.0 context (GLFW), and the input the viewer reads.
#pragma once

#include <memory>
#include <optional>
#include <string>

namespace phong {

// clang-format off
enum class Key {
  W, A, S, D, Q, E, Up, Down, Left, Right, P, L, R, Z, Y, F12, Escape, Tab,
  F1, F2, F3, F4, F5, F6, F7, F8, F9, F10, F11,
  Count
};
// clang-format on

// A key pressed since it was last asked about, and the modifiers held as it went down.
struct KeyPress {
  bool pressed = false;
  bool control = false, shift = false;
};

class Window {
 public:
  // Nothing, with `error` saying why, when there is no display or no GL ES context.
  // `samples`: multisampling of the window's framebuffer (0: one sample per pixel).
  static std::optional<Window> open(int width, int height, const std::string& title,
                                    std::string& error, int samples = 4);

  Window(Window&&) noexcept;
  Window& operator=(Window&&) noexcept;
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;
  ~Window();

  bool shouldClose() const;
  void requestClose();
  void pollEvents();
  void swapBuffers();
  void setTitle(const std::string& title);
  void framebufferSize(int& width, int& height) const;
  double time() const;  // seconds since the window opened

  bool isDown(Key k) const;
  bool wasPressed(Key k) { return takePress(k).pressed; }  // since the last call (an edge)
  KeyPress takePress(Key k);
  bool controlDown() const;  // either Ctrl key
  bool mouseDragging() const;
  void mouseDelta(double& dx, double& dy);  // movement since the last call

  // Binds the window's own framebuffer for drawing and reading.
  void bindFramebuffer();
  // Clears the bound framebuffer to one colour (a frame with no scene to draw).
  void clear(float r, float g, float b);

  struct State;

 private:
  explicit Window(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace phong
