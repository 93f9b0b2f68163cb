#include "gpu/panel.h"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "gpu/gl.h"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace phong {

struct Panel::State {
  ImGuiContext* context = nullptr;
  bool glfw = false, opengl = false;  // which backends started
  ~State() {
    if (!context) return;
    ImGui::SetCurrentContext(context);
    if (opengl) ImGui_ImplOpenGL3_Shutdown();
    if (glfw) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext(context);
  }
};

std::optional<Panel> Panel::create(Window&, std::string& error) {
  GLFWwindow* native = glfwGetCurrentContext();
  if (!native) {
    error = "the panel needs the window's context to be current";
    return std::nullopt;
  }
  auto state = std::make_unique<State>();
  state->context = ImGui::CreateContext();
  ImGui::SetCurrentContext(state->context);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini left in the working folder
  ImGui::StyleColorsDark();
  // The backends chain to the window's own callbacks (keys), so the viewer still sees them.
  state->glfw = ImGui_ImplGlfw_InitForOpenGL(native, true);
  if (!state->glfw) {
    error = "ImGui's GLFW backend does not start";
    return std::nullopt;
  }
  state->opengl = ImGui_ImplOpenGL3_Init("#version 300 es");
  if (!state->opengl || !ImGui_ImplOpenGL3_CreateDeviceObjects()) {
    error = "ImGui's OpenGL backend does not start on this OpenGL ES context";
    return std::nullopt;
  }
  while (glGetError() != GL_NO_ERROR) {
  }
  return Panel(std::move(state));
}

Panel::Panel(std::unique_ptr<State> state) : state_(std::move(state)) {}
Panel::Panel(Panel&&) noexcept = default;
Panel& Panel::operator=(Panel&&) noexcept = default;
Panel::~Panel() = default;

void Panel::newFrame() {
  ImGui::SetCurrentContext(state_->context);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  // A browser's clock can stand still between frames; ImGui needs time to pass.
  ImGuiIO& io = ImGui::GetIO();
  if (io.DeltaTime <= 0.0f) io.DeltaTime = 1e-6f;
  ImGui::NewFrame();
}

void Panel::render() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  // The backend is written for desktop GL too and asks for states ES lacks (polygon mode): its
  // errors are dropped here, so that the renderer's own check after an upload sees only its own.
  while (glGetError() != GL_NO_ERROR) {
  }
}

bool Panel::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool Panel::wantsKeyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

}  // namespace phong
