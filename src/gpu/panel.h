// Dear ImGui on the viewer's window: its context and its GLFW and OpenGL ES 3.0 backends. The
// widgets are built between newFrame() and render() with imgui.h alone.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "gpu/window.h"

namespace phong {

class Panel {
 public:
  // On `window`, whose context must be current; nothing, with `error` saying why, when the
  // backends do not start. The panel must be destroyed before the window.
  static std::optional<Panel> create(Window& window, std::string& error);

  Panel(Panel&&) noexcept;
  Panel& operator=(Panel&&) noexcept;
  Panel(const Panel&) = delete;
  Panel& operator=(const Panel&) = delete;
  ~Panel();

  // Starts a frame of widgets: after Window::pollEvents, before any ImGui:: call.
  void newFrame();
  // Draws the frame's widgets over the bound framebuffer.
  void render();

  // Whether the widgets take the mouse (over the panel, dragging a slider) or the keyboard
  // (typing in a field): then the viewer's own controls leave them alone.
  bool wantsMouse() const;
  bool wantsKeyboard() const;

 private:
  struct State;
  explicit Panel(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace phong
