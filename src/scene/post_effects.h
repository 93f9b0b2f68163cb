// Post effects ready to draw: an EM.txt's effects, its shaders read, and the engine's own (bw,
// blur, bloom, dof). The scene is drawn into target 1; each pass then draws one quad through an
// effect shader into a target (N) or the screen (0), reading up to three targets' textures (the
// engine's bloom also copies and adds: PassDraw).
// docs/EFFECTS.md says what each does. No GL here.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "formats/em.h"
#include "scene/meanings.h"
#include "scene/uniforms.h"

namespace phong {

// How a pass draws: EM.txt's passes are all Quad.
enum class PassDraw {
  Quad,  // clears its target, then one quad over it through its shader
  // Its first input copied into its target (a blit; where the target cannot take one, as a
  // multisampled window cannot, its shader's quad).
  Copy,
  // Added onto what its target holds (blended one to one, not cleared), drawn as a grid of
  // square cells `grid` target pixels wide, a point each, whose corners' values the vertex stage
  // reads and the fragment stage interpolates: on a CPU rasteriser that costs less than a
  // filtered read per pixel, and a cell that adds nothing is not drawn.
  AddGrid,
};

struct EffectPass {
  std::string name;
  int shader = 0;  // index into Scene::effectShaders
  std::array<PassInput, kPassInputs> inputs{};
  int target = 0;           // 0: the screen; N: target N
  std::vector<float> data;  // OtherData
  int line = 0;             // where EM.txt writes it (0: the engine's)
  PassDraw draw = PassDraw::Quad;
  int grid = 0;  // AddGrid's cell, in target pixels
};

struct PostEffect {
  int id = 0;  // EM.txt's ID; the engine's are numbered after the file's
  std::string name;
  bool engine = false;
  // Target N is the frame's size divided by divisors[N - 1] (EM.txt's: all 1).
  std::vector<int> divisors;
  std::vector<EffectPass> passes;
};

// The engine's effects, by name.
inline constexpr std::array<std::string_view, 4> kEngineEffects = {"bw", "blur", "bloom", "dof"};

// "engine:bloom" names the engine's bloom even where an EM.txt effect is called Bloom.
inline constexpr std::string_view kEnginePrefix = "engine:";

// The effect `nameOrId` names: an EM.txt effect by ID or by name in any case, else an engine
// effect by name (or kEnginePrefix and its name); nullopt when none does.
std::optional<size_t> findEffect(std::span<const PostEffect> effects, std::string_view nameOrId);
// "BW (ID 0), Blur (ID 1), ..., bw, blur, bloom, dof": for messages.
std::string effectList(std::span<const PostEffect> effects);

// The pass input a sampler of `role` (and `index`, for INPUT k) reads: INPUT k its k-th,
// INPUT_COLOR its first colour input, INPUT_DEPTH its first depth input, INPUT_BLUR its last
// colour input (its first when it has one). nullopt: the pass gives it nothing.
std::optional<size_t> effectInputPosition(UniformRole role, int index,
                                          const std::array<PassInput, kPassInputs>& inputs);

// What a pass's shader reads besides its inputs.
struct EffectFrame {
  int width = 0, height = 0;  // the pass's target's
  float nearPlane = 0.1f, farPlane = 500.0f;
  float focus = 10.0f;  // the camera's distance to its target: what depth of field keeps sharp
};
// step = OtherData[0] * (1/w, 1/h, sqrt(2)/2/w, sqrt(2)/2/h); with five numbers, near, far, fade
// and clarity are OtherData[1..4], else the camera's near and far, the focus distance and half
// of it.
EffectUniforms effectUniforms(const EffectPass& pass, const EffectFrame& frame);

}  // namespace phong
