// Move-only owners of OpenGL ES objects: each deletes its object when it goes out of scope.
// Every one must be destroyed while the context that made it is current.
#pragma once

#include <GLES3/gl3.h>

#include <utility>

namespace phong::gl {

// One GL name and the function that deletes it.
template <class Traits>
class Handle {
 public:
  Handle() = default;
  explicit Handle(GLuint id) : id_(id) {}
  ~Handle() { reset(); }
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  // A new object of this kind.
  static Handle create() { return Handle(Traits::create()); }

  GLuint get() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  void reset() {
    if (id_ != 0) Traits::destroy(id_);
    id_ = 0;
  }

 private:
  GLuint id_ = 0;
};

namespace detail {
// Objects made and deleted in batches of one (glGen* / glDelete*).
template <void (*Gen)(GLsizei, GLuint*), void (*Del)(GLsizei, const GLuint*)>
struct Batched {
  static GLuint create() {
    GLuint id = 0;
    Gen(1, &id);
    return id;
  }
  static void destroy(GLuint id) { Del(1, &id); }
};

inline void genBuffers(GLsizei n, GLuint* ids) { glGenBuffers(n, ids); }
inline void deleteBuffers(GLsizei n, const GLuint* ids) { glDeleteBuffers(n, ids); }
inline void genVertexArrays(GLsizei n, GLuint* ids) { glGenVertexArrays(n, ids); }
inline void deleteVertexArrays(GLsizei n, const GLuint* ids) { glDeleteVertexArrays(n, ids); }
inline void genTextures(GLsizei n, GLuint* ids) { glGenTextures(n, ids); }
inline void deleteTextures(GLsizei n, const GLuint* ids) { glDeleteTextures(n, ids); }
inline void genFramebuffers(GLsizei n, GLuint* ids) { glGenFramebuffers(n, ids); }
inline void deleteFramebuffers(GLsizei n, const GLuint* ids) { glDeleteFramebuffers(n, ids); }
inline void genRenderbuffers(GLsizei n, GLuint* ids) { glGenRenderbuffers(n, ids); }
inline void deleteRenderbuffers(GLsizei n, const GLuint* ids) { glDeleteRenderbuffers(n, ids); }

struct ProgramTraits {
  static GLuint create() { return glCreateProgram(); }
  static void destroy(GLuint id) { glDeleteProgram(id); }
};
struct ShaderTraits {
  static void destroy(GLuint id) { glDeleteShader(id); }
};
}  // namespace detail

using Buffer = Handle<detail::Batched<detail::genBuffers, detail::deleteBuffers>>;
using VertexArray = Handle<detail::Batched<detail::genVertexArrays, detail::deleteVertexArrays>>;
using Texture = Handle<detail::Batched<detail::genTextures, detail::deleteTextures>>;
using Framebuffer = Handle<detail::Batched<detail::genFramebuffers, detail::deleteFramebuffers>>;
using Renderbuffer = Handle<detail::Batched<detail::genRenderbuffers, detail::deleteRenderbuffers>>;
using Program = Handle<detail::ProgramTraits>;
// Made with Shader(glCreateShader(stage)): the stage is an argument, so there is no create().
using Shader = Handle<detail::ShaderTraits>;

}  // namespace phong::gl
