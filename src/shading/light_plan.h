// How an object's lights reach the engine's lit shaders (phong, paint, normalmap, terrain): a few
// lights are compiled into a program of the object's own (the specialised path); past
// kSpecialisedLights its ranged lights are looked up per pixel in the clusters they reach (the
// clustered path, light_clusters.h), its unranged ones stay compiled in. Plain CPU work: the
// renderer follows the plan, `phong check` prints it.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace phong {

// What the lit shaders' uniform arrays hold (lighting.fs.glsl's MAX_LIGHTS).
inline constexpr int kSpecialisedLights = 16;

// The most shadowed lights one object reads (shaders/shadows.fs.glsl); past them its lights
// with SHADOW ON light it without a shadow.
inline constexpr int kMaxShadowedLights = 4;

enum class LightPath { Specialised, Clustered };

struct LightPlan {
  LightPath path = LightPath::Specialised;
  // Scene light indices the uniform arrays hold, in the object's order.
  std::vector<int> uniformLights;
  // Clustered: scene light indices read from the cluster lists, ascending, each once.
  std::vector<int> clusteredLights;
  // Of uniformLights, those whose shadows it receives, in the same order.
  std::vector<int> shadowedLights;
  // Lights with SHADOW ON that light it without a shadow (past kMaxShadowedLights).
  std::vector<int> unshadowedLights;
};

// Whether `light` has a reach: a point or spot light with RANGE > 0.
bool isRanged(const Light& light);

// The plan for `o`: with at most kSpecialisedLights lights, or a shader that cannot look lights
// up (`mayCluster` false: not one of the engine's lit shaders), all of them in the uniforms;
// with more, its first kSpecialisedLights unranged lights specialised and every other light
// clustered (an unranged one there reaches every cluster). Indices outside `lights` are skipped.
// An object that receives shadows through a shader that can look lights up takes the shadows of
// its first kMaxShadowedLights lights with SHADOW ON; those are always compiled in.
LightPlan planLights(const Object& o, std::span<const Light> lights, bool mayCluster);

// What `phong check` says of a plan: "specialised: 3 compiled in", "clustered: 1000 looked up
// per pixel, 1 compiled in".
// The light whose shadow a course shader of `o` reads (LIGHT_SPACE_MATRIX, SHADOW_MAP): its first
// with SHADOW ON that is directional or spot (one map each), when it receives shadows; -1: none.
int courseShadowLight(const Object& o, std::span<const Light> lights);

std::string describe(const LightPlan& plan);

}  // namespace phong
