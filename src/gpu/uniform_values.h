// The values of a program's uniforms, grouped by how often they change (scene/meanings): the
// frame's (every light at this time, each computed once), the pass's view, and each object's;
// set by meaning from the table of meanings.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "gpu/pass.h"
#include "gpu/program.h"
#include "scene/meanings.h"
#include "scene/scene.h"
#include "scene/uniforms.h"

namespace phong {

class ClusteredLights;
class ShadowMaps;

// What every object of a pass shares: its frame's and its view's uniforms, and the scene's
// ambient weight and fog, for objects without their own.
struct FrameValues {
  FrameUniforms frame;
  PassUniforms pass;
  float ambientWeight = 0.0f;
  Fog fog;                 // the scene's; without one, a fog that starts beyond anything drawn
  bool clustered = false;  // whether the clustered path's light mask is bound
  const ShadowMaps* shadows = nullptr;  // the maps objects read their lights' shadows from
};

// `view`'s values: the scene's `lights` that `uniformLights` names (the objects' uniform
// lights, indices into `lights`) at view.seconds; the clusters' view when there are clusters.
FrameValues frameValues(const View& view, const std::vector<Light>& lights,
                        std::span<const int> uniformLights, glm::vec3 ambientColor,
                        float ambientWeight, const std::optional<Fog>& fog, float farPlane,
                        const ClusteredLights* clustered);

// `o`'s values in `frame`, lit by the scene lights `uniformLights` (which must outlive them);
// `maskRow`: its rows in the clusters' light mask (-1: it takes them all); `shadowedLights`:
// those whose shadows it takes, in the order of its program's maps.
ObjectUniforms objectValues(const Object& o, const std::vector<int>& uniformLights, int maskRow,
                            const FrameValues& frame, std::span<const int> shadowedLights = {});

// Sets a non-sampler uniform to the value its meaning takes.
void setUniform(const UniformSlot& u, const FrameValues& frame, const ObjectUniforms& object);
// Sets a non-sampler, non-light uniform from `values` (a post effect pass's).
void setUniform(const UniformSlot& u, const UniformValues& values);

}  // namespace phong
