// EM.txt: the course's post effects. Shaders (a vertex and a fragment file each), a number of
// framebuffers (FBO 1..n, each the frame's size), and effects: passes that each draw one quad
// through an EM shader into a framebuffer or the screen, reading up to three framebuffer
// textures. docs/FORMATS.md gives the grammar and its dialects.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "formats/diagnostics.h"
#include "formats/keys.h"
#include "formats/record.h"
#include "formats/rm.h"

namespace phong {

struct EmShaderDesc {
  RecordHead head;
  PathRef vs;
  PathRef fs;
  std::vector<BindingLine> bindings;  // UNIFORM name MEANING lines of the record
};

// One of a pass's three inputs: FBO N's colour ("Nc") or depth ("Nd") texture, or none ("0").
enum class InputKind { None, Colour, Depth };
struct PassInput {
  InputKind kind = InputKind::None;
  int fbo = 0;  // 1..fboCount when kind is not None
  Place place;  // line 0: not written
};
inline constexpr size_t kPassInputs = 3;
// The most FBOs a file may ask for (NoFBO); the course's files use 3.
inline constexpr int kMaxFbos = 16;

struct EmPass {
  int id = 0;
  std::string label;  // a label after the pass ID, as written
  Place place;        // the PassID line
  std::string name;   // PassName; empty when the pass has none
  int shader = 0;     // an EM shader's ID (checked to exist)
  Place shaderPlace;
  std::array<PassInput, kPassInputs> inputs{};  // input i is texture unit i
  int target = 0;                               // 0: the screen, N: FBO N
  Place targetPlace;
  std::vector<NumberRef> data;  // OtherData, as many numbers as written
};

struct EmEffect {
  RecordHead head;
  std::string name;  // Name; empty when the effect has none
  Place namePlace;
  std::vector<EmPass> passes;
};

struct EmFile {
  std::vector<EmShaderDesc> shaders;
  int fboCount = 0;  // NoFBO (or #FBO: n)
  Place fboPlace;
  std::vector<EmEffect> effects;
};

// Reads an EM.txt. What cannot be run (a pass naming a missing shader, an FBO past the count, a
// pass reading the FBO it writes) is an error; the effect stays in the result so that messages
// about it can point at it (an FBO number past the count reads as none, or as the screen for a
// target), but callers run only a file without errors.
EmFile parseEm(std::string_view text, std::string_view file, Diagnostics& out);

// The rows of the reader's tables: sections and each section's keys.
std::vector<KeyPattern> emKeyPatterns();

// The EM shader with `id`, or nullptr.
const EmShaderDesc* findEmShader(const EmFile& em, int id);

}  // namespace phong
