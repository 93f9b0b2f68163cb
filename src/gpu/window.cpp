#include "gpu/window.h"

#include <array>

#define GLFW_INCLUDE_ES3
#include <GLFW/glfw3.h>

namespace phong {

struct Window::State {
  GLFWwindow* window = nullptr;
  std::array<KeyPress, static_cast<size_t>(Key::Count)> pressed{};
  double lastX = 0, lastY = 0;
  bool haveMouse = false;
  ~State() {
    if (window) glfwDestroyWindow(window);
    glfwTerminate();
  }
};

namespace {

int glfwKey(Key k) {
  switch (k) {
    case Key::W: return GLFW_KEY_W;
    case Key::A: return GLFW_KEY_A;
    case Key::S: return GLFW_KEY_S;
    case Key::D: return GLFW_KEY_D;
    case Key::Q: return GLFW_KEY_Q;
    case Key::E: return GLFW_KEY_E;
    case Key::Up: return GLFW_KEY_UP;
    case Key::Down: return GLFW_KEY_DOWN;
    case Key::Left: return GLFW_KEY_LEFT;
    case Key::Right: return GLFW_KEY_RIGHT;
    case Key::P: return GLFW_KEY_P;
    case Key::L: return GLFW_KEY_L;
    case Key::R: return GLFW_KEY_R;
    case Key::Z: return GLFW_KEY_Z;
    case Key::Y: return GLFW_KEY_Y;
    case Key::F12: return GLFW_KEY_F12;
    case Key::Escape: return GLFW_KEY_ESCAPE;
    case Key::Tab: return GLFW_KEY_TAB;
    case Key::F1: case Key::F2: case Key::F3: case Key::F4: case Key::F5: case Key::F6:
    case Key::F7: case Key::F8: case Key::F9: case Key::F10: case Key::F11:
      return GLFW_KEY_F1 + (static_cast<int>(k) - static_cast<int>(Key::F1));
    case Key::Count: break;
  }
  return GLFW_KEY_UNKNOWN;
}

void onKey(GLFWwindow* w, int key, int, int action, int mods) {
  auto* s = static_cast<Window::State*>(glfwGetWindowUserPointer(w));
  if (action != GLFW_PRESS) return;
  for (size_t i = 0; i < s->pressed.size(); ++i)
    if (glfwKey(static_cast<Key>(i)) == key)
      s->pressed[i] = {true, (mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_SHIFT) != 0};
}

std::string lastGlfwError() {
#if defined(__EMSCRIPTEN__)
  // Emscripten's GLFW is 3.2, without glfwGetError.
  return "the browser gives no WebGL2 context";
#else
  const char* text = nullptr;
  glfwGetError(&text);
  return text ? text : "unknown error";
#endif
}

}  // namespace

std::optional<Window> Window::open(int width, int height, const std::string& title,
                                   std::string& error, int samples) {
  if (!glfwInit()) {
    error = "cannot open a window: " + lastGlfwError() +
            " (no display? use 'phong render' to draw without one)";
    glfwTerminate();
    return std::nullopt;
  }
  auto state = std::make_unique<State>();
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  glfwWindowHint(GLFW_SAMPLES, samples);
#if defined(__EMSCRIPTEN__)
  // An opaque canvas: where blending leaves alpha below 1 the page must not show through.
  glfwWindowHint(GLFW_ALPHA_BITS, 0);
#endif
  // The native context API first, then EGL, which some drivers only offer for GL ES.
  for (int api : {GLFW_NATIVE_CONTEXT_API, GLFW_EGL_CONTEXT_API}) {
    glfwWindowHint(GLFW_CONTEXT_CREATION_API, api);
    state->window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (state->window) break;
  }
  if (!state->window) {
    error = "cannot create a window with an OpenGL ES 3.0 context: " + lastGlfwError();
    return std::nullopt;
  }
  glfwSetWindowUserPointer(state->window, state.get());
  glfwSetKeyCallback(state->window, onKey);
  glfwMakeContextCurrent(state->window);
  glfwSwapInterval(1);
  glfwSetTime(0.0);
  return Window(std::move(state));
}

Window::Window(std::unique_ptr<State> state) : state_(std::move(state)) {}
Window::Window(Window&&) noexcept = default;
Window& Window::operator=(Window&&) noexcept = default;
Window::~Window() = default;

bool Window::shouldClose() const { return glfwWindowShouldClose(state_->window); }
void Window::requestClose() { glfwSetWindowShouldClose(state_->window, GLFW_TRUE); }
void Window::pollEvents() { glfwPollEvents(); }
void Window::swapBuffers() { glfwSwapBuffers(state_->window); }
void Window::setTitle(const std::string& title) { glfwSetWindowTitle(state_->window, title.c_str()); }
void Window::framebufferSize(int& width, int& height) const {
  glfwGetFramebufferSize(state_->window, &width, &height);
}
double Window::time() const { return glfwGetTime(); }

bool Window::isDown(Key k) const { return glfwGetKey(state_->window, glfwKey(k)) == GLFW_PRESS; }

bool Window::controlDown() const {
  return glfwGetKey(state_->window, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
         glfwGetKey(state_->window, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
}

KeyPress Window::takePress(Key k) {
  KeyPress& p = state_->pressed[static_cast<size_t>(k)];
  const KeyPress was = p;
  p = KeyPress{};
  return was;
}

bool Window::mouseDragging() const {
  return glfwGetMouseButton(state_->window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
}

void Window::mouseDelta(double& dx, double& dy) {
  double x = 0, y = 0;
  glfwGetCursorPos(state_->window, &x, &y);
  dx = state_->haveMouse ? x - state_->lastX : 0.0;
  dy = state_->haveMouse ? y - state_->lastY : 0.0;
  state_->lastX = x;
  state_->lastY = y;
  state_->haveMouse = true;
}

void Window::bindFramebuffer() { glBindFramebuffer(GL_FRAMEBUFFER, 0); }

void Window::clear(float r, float g, float b) {
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glClearColor(r, g, b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

}  // namespace phong
