#include "gpu/markers.h"

#include <array>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gpu/gl.h"

namespace phong {

std::vector<Marker> lightMarkers(const Scene& scene, double seconds, glm::vec3 eye) {
  std::vector<Marker> out;
  for (const Light& l : scene.lights) {
    if (l.type == LightType::Directional) continue;
    const LightState s = lightAt(l, seconds);
    out.push_back({s.position, s.color, 0.015f * glm::length(s.position - eye)});
  }
  return out;
}

namespace {

constexpr const char* kVertex = R"(#version 300 es
in vec3 a_posL;
uniform mat4 u_WVP;
void main() { gl_Position = u_WVP * vec4(a_posL, 1.0); }
)";

constexpr const char* kFragment = R"(#version 300 es
precision mediump float;
uniform vec3 u_color;
out vec4 o_color;
void main() { o_color = vec4(u_color, 1.0); }
)";

GLuint compile(GLenum type, const char* source, std::string& error) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    std::array<char, 1024> log{};
    glGetShaderInfoLog(s, static_cast<GLsizei>(log.size()), nullptr, log.data());
    error = std::string("light marker shader: ") + log.data();
    glDeleteShader(s);
    return 0;
  }
  return s;
}

}  // namespace

struct MarkerPainter::State {
  gl::Program program;
  gl::Buffer vertices, indices;
  gl::VertexArray vao;
  GLint wvp = -1, color = -1;
};

std::optional<MarkerPainter> MarkerPainter::create(std::string& error) {
  auto s = std::make_unique<State>();
  GLuint vs = compile(GL_VERTEX_SHADER, kVertex, error);
  GLuint fs = vs ? compile(GL_FRAGMENT_SHADER, kFragment, error) : 0;
  if (!fs) {
    if (vs) glDeleteShader(vs);
    return std::nullopt;
  }
  s->program = gl::Program::create();
  glAttachShader(s->program.get(), vs);
  glAttachShader(s->program.get(), fs);
  glBindAttribLocation(s->program.get(), 0, "a_posL");
  glLinkProgram(s->program.get());
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(s->program.get(), GL_LINK_STATUS, &ok);
  if (!ok) {
    error = "light marker shader: link failed";
    return std::nullopt;
  }
  s->wvp = glGetUniformLocation(s->program.get(), "u_WVP");
  s->color = glGetUniformLocation(s->program.get(), "u_color");
  // An octahedron: reads as a small gem from any side.
  const float v[] = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
  const GLushort i[] = {0, 2, 4, 4, 2, 1, 1, 2, 5, 5, 2, 0, 4, 3, 0, 1, 3, 4, 5, 3, 1, 0, 3, 5};
  s->vao = gl::VertexArray::create();
  glBindVertexArray(s->vao.get());
  s->vertices = gl::Buffer::create();
  glBindBuffer(GL_ARRAY_BUFFER, s->vertices.get());
  glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  s->indices = gl::Buffer::create();
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, s->indices.get());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof i, i, GL_STATIC_DRAW);
  glBindVertexArray(0);
  return MarkerPainter(std::move(s));
}

MarkerPainter::MarkerPainter(std::unique_ptr<State> s) : state_(std::move(s)) {}
MarkerPainter::MarkerPainter(MarkerPainter&&) noexcept = default;
MarkerPainter& MarkerPainter::operator=(MarkerPainter&&) noexcept = default;
MarkerPainter::~MarkerPainter() = default;

void MarkerPainter::draw(const glm::mat4& viewProjection, std::span<const Marker> markers) {
  glUseProgram(state_->program.get());
  glBindVertexArray(state_->vao.get());
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  for (const Marker& m : markers) {
    glm::mat4 world(m.size);
    world[3] = glm::vec4(m.position, 1.0f);
    const glm::mat4 wvp = viewProjection * world;
    glUniformMatrix4fv(state_->wvp, 1, GL_FALSE, glm::value_ptr(wvp));
    glUniform3fv(state_->color, 1, glm::value_ptr(m.color));
    glDrawElements(GL_TRIANGLES, 24, GL_UNSIGNED_SHORT, nullptr);
  }
  glBindVertexArray(0);
}

}  // namespace phong
