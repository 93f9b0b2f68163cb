// The programs the renderer compiles per light signature for the engine's lit shaders (those
// marked "// phong:specialise-lights", see shaders/lighting.fs.glsl): the defines that
// specialise them for an object's lights.
#pragma once

#include <span>
#include <string>

#include "gpu/program.h"
#include "gpu/shadow_maps.h"
#include "scene/scene.h"
#include "shading/light_plan.h"

namespace phong {

// 0 directional, 1 point, 2 spot: u_light_type's codes.
float lightTypeCode(LightType t);

// Whether `program` reads the specular power (u_specular_power is active in it).
bool readsSpecularPower(const ShaderProgram& program);

// Whether `shader`'s vertex stage copies the lighting uniforms into flat varyings.
bool passesLights(const Shader& shader);

// The defines that specialise the shader for the lights `lightIndices` of `o` (see the .cpp),
// those of `shadowedLights` that have maps in `shadows` with their shadows.
std::string lightDefines(const Object& o, std::span<const int> lightIndices,
                         std::span<const Light> lights, bool integerPower, bool flatInputs,
                         int varyingComponents, std::span<const int> shadowedLights = {},
                         const ShadowMaps* shadows = nullptr);

// The light signature create() compiles `o`'s program for (`own`: its shader's general
// program, `plan`: planLights's, `clusterDefines`: what a clustered plan adds); empty when its
// shader is not specialised per light signature.
std::string signatureOf(const Object& o, const LightPlan& plan, const Scene& scene,
                        const ShaderProgram& own, int lightComponents,
                        const std::string& clusterDefines, const ShadowMaps* shadows);

}  // namespace phong
