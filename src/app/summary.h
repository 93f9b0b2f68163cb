// The human summary `phong check` prints.
#pragma once

#include <string>

#include "gpu/renderer.h"
#include "scene/scene.h"

namespace phong {

std::string summarize(const Scene& scene);

// Per shader, how each active uniform and attribute was bound: name, type, meaning, rule.
std::string formatBindings(const Scene& scene, const Renderer& renderer);
// One shader's table of formatBindings, under `title` (one line when every input is exact).
std::string bindingTable(const std::string& title, const ShaderBindings& bindings);

// What `phong render --stats` prints: a line per object with its pixels in the frame (width x
// height), and for one with none, why (with the inputs its shader leaves unset that matter).
// render --stats's line on the shadow maps, `drawMs` the time drawing all of them takes.
std::string formatShadowStats(const ShadowMaps& maps, double drawMs);

std::string formatStats(const Scene& scene, const Renderer& renderer,
                        const std::vector<ObjectStats>& stats, int width, int height);

// The inputs of scene shader `shader` left unset that matter to the picture (a matrix, a
// sampler, a light field): "u_matT (mat4), u_glow (float)"; empty when none.
std::string unsetInputs(const Renderer& renderer, size_t shader);

}  // namespace phong
