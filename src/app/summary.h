// The human summary `phong check` prints.
#pragma once

#include <string>

#include "gpu/renderer.h"
#include "scene/scene.h"

namespace phong {

std::string summarize(const Scene& scene);

// Per shader, how each active uniform and attribute was bound: name, type, meaning, rule.
std::string formatBindings(const Scene& scene, const Renderer& renderer);

// What `phong render --stats` prints: a line per object with its pixels in the frame (width x
// height), and for one with none, why.
std::string formatStats(const Scene& scene, const std::vector<ObjectStats>& stats, int width,
                        int height);

}  // namespace phong
