// Shader inputs bound by meaning: the words of names nobody here has seen, their GLSL types,
// samplers by number and by declaration order, struct arrays, 1-based numbering, RM.txt lines.
#include "scene/shader_binding.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace phong {
namespace {

using T = InputType;

UniformBinding bindOne(const std::string& name, InputType type, int size = 1) {
  const std::vector<ShaderInput> uniforms{{name, type, size, 0}};
  ShaderBindings b = bindShaderInputs(uniforms, {}, {});
  EXPECT_EQ(b.uniforms.size(), 1u);
  return b.uniforms.empty() ? UniformBinding{} : b.uniforms[0];
}

void expectRole(const std::string& name, InputType type, UniformRole role, int size = 1) {
  const UniformBinding b = bindOne(name, type, size);
  EXPECT_EQ(b.role, role) << name << " bound to " << meaningName(b.role) << " (" << b.why << ")";
  EXPECT_NE(b.rule, BindRule::Unset) << name << ": " << b.why;
}

void expectUnset(const std::string& name, InputType type, const std::string& why = {}) {
  const UniformBinding b = bindOne(name, type);
  EXPECT_EQ(b.rule, BindRule::Unset) << name << " bound to " << meaningName(b.role);
  EXPECT_EQ(b.role, UniformRole::Unknown) << name;
  EXPECT_NE(b.why.find(why), std::string::npos) << name << ": " << b.why;
}

TEST(NameWords, SplitsAtUnderscoresCaseChangesAndDigits) {
  EXPECT_EQ(nameWords("u_mvpMatrix"), (std::vector<std::string>{"u", "mvp", "matrix"}));
  EXPECT_EQ(nameWords("u_posCamW"), (std::vector<std::string>{"u", "pos", "cam", "w"}));
  EXPECT_EQ(nameWords("uTextureCube0"), (std::vector<std::string>{"u", "texture", "cube", "0"}));
  EXPECT_EQ(nameWords("WVPMatrix"), (std::vector<std::string>{"wvp", "matrix"}));
  EXPECT_EQ(nameWords("u_Texture12"), (std::vector<std::string>{"u", "texture", "12"}));
  EXPECT_EQ(nameWords("u_light[2].isDirection"),
            (std::vector<std::string>{"u", "light", "2", "is", "direction"}));
}

// Every name that worked before binds exactly.
TEST(ShaderBinding, TheEnginesNamesAreExact) {
  for (const char* name : {"u_WVP", "u_MVP", "MVP", "u_mvp", "u_wvp"}) {
    const UniformBinding b = bindOne(name, T::Mat4);
    EXPECT_EQ(b.role, UniformRole::WorldViewProjection) << name;
    EXPECT_EQ(b.rule, BindRule::Exact) << name;
  }
  EXPECT_EQ(bindOne("u_ambient_color", T::Vec3).rule, BindRule::Exact);
  EXPECT_EQ(bindOne("u_pos_dir", T::Vec3, 10).role, UniformRole::LightPosDir);
  EXPECT_EQ(bindOne("u_texture3", T::Sampler2D).index, 3);
  EXPECT_EQ(bindOne("u_texture3", T::Sampler2D).rule, BindRule::Exact);
}

TEST(ShaderBinding, MatricesByTheirFactors) {
  for (const char* name : {"u_mvpMatrix", "u_modelViewProjection", "uWorldViewProj", "wvp_matrix",
                           "u_matrixMVP", "u_PVM", "gModelViewProjectionMatrix"})
    expectRole(name, T::Mat4, UniformRole::WorldViewProjection);
  for (const char* name : {"u_Model", "u_maModel", "u_maWorld", "worldMatrix", "u_M", "model",
                           "u_ModelMatrix", "mWorld"})
    expectRole(name, T::Mat4, UniformRole::World);
  for (const char* name : {"u_View", "view", "m_lookAt", "u_viewMatrix", "u_cameraMatrix"})
    expectRole(name, T::Mat4, UniformRole::View);
  for (const char* name : {"u_Projection", "projection", "u_proj", "u_perspective", "projMatrix"})
    expectRole(name, T::Mat4, UniformRole::Projection);
  for (const char* name : {"u_viewProj", "u_VPMatrix", "viewProjectionMatrix"})
    expectRole(name, T::Mat4, UniformRole::ViewProjection);
  for (const char* name : {"u_maViewModel", "u_modelView", "u_MV", "worldViewMatrix"})
    expectRole(name, T::Mat4, UniformRole::WorldView);
  for (const char* name : {"u_NormalMatrix", "normalMat", "u_matNormal"})
    expectRole(name, T::Mat3, UniformRole::NormalMatrix);
}

TEST(ShaderBinding, MatricesTheWordsCannotSettleStayUnset) {
  expectUnset("u_matT", T::Mat4, "its words name nothing");
  expectUnset("u_transform", T::Mat4, "ambiguous");
  expectUnset("u_modelProjection", T::Mat4, "ambiguous");
  // A light's or shadow map's transform other than its projection times its view.
  expectUnset("u_lightView", T::Mat4, "other than its projection times its view");
  expectUnset("u_lightMVP", T::Mat4, "other than its projection times its view");
  expectUnset("u_shadowBiasMatrix", T::Mat4, "into texture space");
  expectUnset("u_inverseView", T::Mat4, "no transform the engine computes");
  EXPECT_TRUE(bindOne("u_matT", T::Mat4).matters);
}

TEST(ShaderBinding, CameraTimeTilingAndMaterial) {
  for (const char* name : {"u_cameraPos", "u_posCamW", "u_eye", "eyePosition", "u_CameraPosW",
                           "viewPosition", "u_vCamPos"})
    expectRole(name, T::Vec3, UniformRole::CameraPosition);
  // A camera's direction is not its position.
  expectUnset("u_eyeDir", T::Vec3);
  expectUnset("u_cameraForward", T::Vec3);
  for (const char* name : {"u_Time", "time", "uElapsedTime", "g_timer"})
    expectRole(name, T::Float, UniformRole::Time);
  for (const char* name : {"u_tilingFactor", "u_TileCount", "tiling", "uvScale"})
    expectRole(name, T::Float, UniformRole::Tiling);
  for (const char* name : {"material_shininess", "u_specPower", "u_shininess", "u_Gloss"})
    expectRole(name, T::Float, UniformRole::SpecularPower);
  expectRole("u_refractIndex", T::Float, UniformRole::RefractionIndex);
  expectRole("u_Reflectivity", T::Float, UniformRole::Reflectivity);
}

TEST(ShaderBinding, FogAndAmbient) {
  for (const char* name : {"fogStart", "u_FogStart", "u_fog_begin", "uFogNear"})
    expectRole(name, T::Float, UniformRole::FogStart);
  for (const char* name : {"fogRange", "u_fogLength", "u_FogDistance"})
    expectRole(name, T::Float, UniformRole::FogRange);
  for (const char* name : {"u_fogEnd", "fog_far", "u_FogMax"})
    expectRole(name, T::Float, UniformRole::FogEnd);
  for (const char* name : {"fogColor", "u_fog_colour", "u_Fog"})
    expectRole(name, T::Vec4, UniformRole::FogColor);
  expectUnset("u_fogDensity", T::Float, "linear");
  for (const char* name : {"u_ambientColor", "AmbientColour", "light_ambient", "u_amb"})
    expectRole(name, T::Vec4, UniformRole::AmbientColor);
  for (const char* name : {"u_ambientWeight", "u_ambient_strength", "ambientFactor"})
    expectRole(name, T::Float, UniformRole::AmbientWeight);
}

TEST(ShaderBinding, LightFieldsInArrays) {
  expectRole("u_lightColor", T::Vec3, UniformRole::LightColor, 8);
  expectRole("u_lights_colour", T::Vec4, UniformRole::LightColor, 8);
  expectRole("u_lightPos", T::Vec3, UniformRole::LightPosDir, 8);
  expectRole("u_LightPosDir", T::Vec3, UniformRole::LightPosDir, 8);
  expectRole("u_lightType", T::Int, UniformRole::LightType, 8);
  expectRole("u_lightSpecular", T::Vec3, UniformRole::LightSpecularColor, 8);
  expectRole("u_lightRange", T::Float, UniformRole::LightRange, 8);
  expectRole("u_spotLightDir", T::Vec3, UniformRole::LightSpotDirection, 8);
  expectRole("u_lightSpotCutoff", T::Vec2, UniformRole::LightSpotCos, 8);
  expectRole("u_lightCount", T::Int, UniformRole::NumLights);
  expectRole("u_NumLight", T::Int, UniformRole::NumLights);
  // Single values are the first light's.
  expectRole("light_position", T::Vec4, UniformRole::LightPosition);
  expectRole("light_diffuse", T::Vec4, UniformRole::LightColor);
  expectRole("light_specular", T::Vec4, UniformRole::LightSpecularColor);
  expectRole("u_lightDirection", T::Vec3, UniformRole::LightPosDir);
  expectUnset("light_constantAttenuation", T::Float, "attenuation");
  EXPECT_TRUE(bindOne("light_constantAttenuation", T::Float).unsupported);
}

TEST(ShaderBinding, StructArrayMembersHoldOneLightEach) {
  std::vector<ShaderInput> in;
  for (int i = 0; i < 3; ++i) {
    const std::string e = "u_light[" + std::to_string(i) + "].";
    in.push_back({e + "color", T::Vec4, 1, 0});
    in.push_back({e + "position", T::Vec3, 1, 0});
    in.push_back({e + "isDirection", T::Bool, 1, 0});
  }
  in.push_back({"lamps[1].colour", T::Vec3, 1, 0});
  in.push_back({"lamps[1].kind", T::Int, 1, 0});
  const ShaderBindings b = bindShaderInputs(in, {}, {});
  ASSERT_EQ(b.uniforms.size(), in.size());
  for (size_t k = 0; k < 9; ++k) {
    const UniformBinding& u = b.uniforms[k];
    EXPECT_EQ(u.element, static_cast<int>(k / 3)) << u.input.name;
    EXPECT_EQ(u.role, (std::vector<UniformRole>{UniformRole::LightColor, UniformRole::LightPosDir,
                                                UniformRole::LightIsDirectional})[k % 3])
        << u.input.name;
  }
  EXPECT_EQ(b.uniforms[9].role, UniformRole::LightColor);
  EXPECT_EQ(b.uniforms[10].role, UniformRole::LightType);
  EXPECT_EQ(b.uniforms[10].element, 1);
}

ShaderBindings bindSamplers(const std::vector<std::pair<std::string, InputType>>& samplers) {
  std::vector<ShaderInput> in;
  int order = 0;
  for (const auto& [name, type] : samplers) in.push_back({name, type, 1, ++order});
  return bindShaderInputs(in, {}, {});
}

int indexOf(const ShaderBindings& b, const std::string& name) {
  for (const UniformBinding& u : b.uniforms)
    if (u.input.name == name) return u.role == UniformRole::Unknown ? -1 : u.index;
  return -2;
}

TEST(ShaderBinding, OneBasedNumberingIsDetectedFromTheSetOfNames) {
  // u_Texture1..3 alone: numbered from 1.
  ShaderBindings b = bindSamplers(
      {{"u_Texture1", T::Sampler2D}, {"u_Texture2", T::Sampler2D}, {"u_Texture3", T::Sampler2D}});
  EXPECT_EQ(indexOf(b, "u_Texture1"), 0);
  EXPECT_EQ(indexOf(b, "u_Texture3"), 2);
  EXPECT_NE(b.uniforms[0].why.find("numbered from 1"), std::string::npos);
  // A lone u_Texture1 is the object's first texture.
  EXPECT_EQ(indexOf(bindSamplers({{"u_Texture1", T::Sampler2D}}), "u_Texture1"), 0);
  // With a blend map that names no number, the blend map takes texture 0 and the numbers stand.
  b = bindSamplers({{"u_BlendMap", T::Sampler2D},
                    {"u_Texture1", T::Sampler2D},
                    {"u_Texture2", T::Sampler2D},
                    {"u_Texture3", T::Sampler2D}});
  EXPECT_EQ(indexOf(b, "u_BlendMap"), 0);
  EXPECT_EQ(indexOf(b, "u_Texture1"), 1);
  EXPECT_EQ(indexOf(b, "u_Texture3"), 3);
  // An unnumbered sampler declared after a lone u_Texture1 takes the texture after it.
  b = bindSamplers({{"u_Texture1", T::Sampler2D}, {"u_normalMap", T::Sampler2D}});
  EXPECT_EQ(indexOf(b, "u_Texture1"), 0);
  EXPECT_EQ(indexOf(b, "u_normalMap"), 1);
  // Numbers from 0 are 0-based; a gap keeps them as written.
  b = bindSamplers({{"tex0", T::Sampler2D}, {"tex1", T::Sampler2D}});
  EXPECT_EQ(indexOf(b, "tex1"), 1);
  b = bindSamplers({{"layer1", T::Sampler2D}, {"layer3", T::Sampler2D}});
  EXPECT_EQ(indexOf(b, "layer1"), 1);
  EXPECT_EQ(indexOf(b, "layer3"), 3);
}

TEST(ShaderBinding, SamplersThatNameNothingTakeTheTexturesLeftInDeclarationOrder) {
  ShaderBindings b = bindSamplers({{"grass", T::Sampler2D},
                                   {"u_texture1", T::Sampler2D},
                                   {"rock", T::Sampler2D},
                                   {"dirt", T::Sampler2D},
                                   {"sky", T::SamplerCube}});
  EXPECT_EQ(indexOf(b, "u_texture1"), 1);
  EXPECT_EQ(indexOf(b, "grass"), 0);
  EXPECT_EQ(indexOf(b, "rock"), 2);
  EXPECT_EQ(indexOf(b, "dirt"), 3);
  EXPECT_EQ(indexOf(b, "sky"), 0);
  for (const UniformBinding& u : b.uniforms)
    if (u.input.name == "rock") {
      EXPECT_EQ(u.rule, BindRule::Order);
    }
  // A lone sampler is texture 0, as GL leaves it.
  EXPECT_EQ(indexOf(bindSamplers({{"whatever", T::Sampler2D}}), "whatever"), 0);
}

TEST(ShaderBinding, CourseShadowInputsByTheirWords) {
  for (const char* name :
       {"u_LightSpaceMatrix", "lightSpaceMatrix", "u_lightVP", "u_lightViewProjection",
        "u_lightMatrix", "u_matLightSpace", "u_shadowViewProj"})
    expectRole(name, T::Mat4, UniformRole::LightSpaceMatrix);
  // A shadow map is no texture of the object's: the blend map after it is texture 0.
  const ShaderBindings b = bindSamplers({{"u_ShadowMap", T::Sampler2D},
                                         {"u_sunShadowTex", T::Sampler2D},
                                         {"u_blend", T::Sampler2D}});
  EXPECT_EQ(b.uniforms[0].role, UniformRole::ShadowMap);
  EXPECT_EQ(b.uniforms[0].rule, BindRule::Exact);
  EXPECT_EQ(b.uniforms[1].role, UniformRole::ShadowMap);
  EXPECT_EQ(b.uniforms[1].rule, BindRule::Words);
  EXPECT_EQ(indexOf(b, "u_blend"), 0);
}

TEST(ShaderBinding, AttributesByWords) {
  const std::vector<ShaderInput> in{
      {"a_posL", T::Vec3, 1, 0},     {"inPosition", T::Vec3, 1, 0}, {"aVertex", T::Vec4, 1, 0},
      {"a_texCoord", T::Vec2, 1, 0}, {"a_uv0", T::Vec2, 1, 0},      {"a_normalL", T::Vec3, 1, 0},
      {"attrNorm", T::Vec3, 1, 0},   {"a_binormL", T::Vec3, 1, 0},  {"a_bitangentL", T::Vec3, 1, 0},
      {"a_tangentL", T::Vec3, 1, 0}, {"inTangent", T::Vec3, 1, 0},  {"a_color", T::Vec4, 1, 0},
      {"a_posNorm", T::Vec3, 1, 0},  {"a_weights", T::Vec4, 1, 0}};
  const std::vector<AttributeRole> want{
      AttributeRole::Position, AttributeRole::Position, AttributeRole::Position,
      AttributeRole::Uv,       AttributeRole::Uv,       AttributeRole::Normal,
      AttributeRole::Normal,   AttributeRole::Binormal, AttributeRole::Binormal,
      AttributeRole::Tangent,  AttributeRole::Tangent,  AttributeRole::VertexColor,
      AttributeRole::Unknown,  AttributeRole::Unknown};
  const ShaderBindings b = bindShaderInputs({}, in, {});
  ASSERT_EQ(b.attributes.size(), in.size());
  for (size_t i = 0; i < in.size(); ++i) EXPECT_EQ(b.attributes[i].role, want[i]) << in[i].name;
  EXPECT_EQ(b.attributes[11].rule, BindRule::Unset);
  EXPECT_NE(b.attributes[12].why.find("ambiguous"), std::string::npos);
}

TEST(ShaderBinding, ExplicitLinesSettleWhatTheWordsCannot) {
  const std::vector<ShaderInput> uniforms{{"u_matT", T::Mat4, 1, 0},   {"sA", T::Sampler2D, 1, 1},
                                          {"sB", T::Sampler2D, 1, 2},  {"u_L[0].c", T::Vec3, 1, 0},
                                          {"u_L[1].c", T::Vec3, 1, 0}, {"u_glow", T::Float, 1, 0}};
  const std::vector<ShaderInput> attributes{{"q", T::Vec3, 1, 0}};
  const std::vector<ExplicitBinding> lines{{false, "u_matT", "WORLD_VIEW_PROJECTION", 1, 1, 1},
                                           {false, "sA", "TEXTURE 1", 2, 1, 1},
                                           {false, "u_L[].c", "LIGHT_COLOR", 3, 1, 1},
                                           {false, "u_glow", "NONE", 4, 1, 1},
                                           {true, "q", "NORMAL", 5, 1, 1}};
  const ShaderBindings b = bindShaderInputs(uniforms, attributes, lines);
  EXPECT_EQ(b.uniforms[0].role, UniformRole::WorldViewProjection);
  EXPECT_EQ(b.uniforms[0].rule, BindRule::Explicit);
  EXPECT_EQ(indexOf(b, "sA"), 1);
  EXPECT_EQ(indexOf(b, "sB"), 0);  // by order: the texture sA leaves
  for (const UniformBinding& u : b.uniforms) {
    if (u.input.name.rfind("u_L[", 0) == 0) {
      EXPECT_EQ(u.role, UniformRole::LightColor);
      EXPECT_EQ(u.element, u.input.name[4] - '0');
    } else if (u.input.name == "u_glow") {
      EXPECT_EQ(u.rule, BindRule::Explicit);
      EXPECT_FALSE(u.matters);
    }
  }
  EXPECT_EQ(b.attributes[0].role, AttributeRole::Normal);
  EXPECT_EQ(b.attributes[0].rule, BindRule::Explicit);
}

TEST(ShaderBinding, AnExplicitMeaningOfTheWrongTypeStaysUnset) {
  const std::vector<ShaderInput> uniforms{{"u_x", T::Vec3, 1, 0}};
  const std::vector<ExplicitBinding> lines{{false, "u_x", "WORLD", 1, 1, 1}};
  const ShaderBindings b = bindShaderInputs(uniforms, {}, lines);
  EXPECT_EQ(b.uniforms[0].rule, BindRule::Unset);
  EXPECT_NE(b.uniforms[0].why.find("takes a mat4, but it is a vec3"), std::string::npos)
      << b.uniforms[0].why;
}

TEST(ShaderBinding, ATypeThatDoesNotFitTheWordsStaysUnset) {
  expectUnset("u_cameraPos", T::Float);
  expectUnset("u_Model", T::Vec3);
  const UniformBinding b = bindOne("u_Model", T::Vec3);
  EXPECT_NE(b.why.find("read as WORLD"), std::string::npos) << b.why;
}

TEST(ShaderBinding, MeaningsAsRmTxtWritesThem) {
  EXPECT_EQ(parseMeaning("world_view_projection", false)->uniform,
            UniformRole::WorldViewProjection);
  EXPECT_EQ(parseMeaning("TEXTURE 2", false)->index, 2);
  EXPECT_EQ(parseMeaning("TEXTURE2", false)->uniform, UniformRole::Texture);
  EXPECT_EQ(parseMeaning("cube_texture 1", false)->uniform, UniformRole::CubeTexture);
  EXPECT_EQ(parseMeaning("NONE", false)->uniform, UniformRole::Unknown);
  EXPECT_EQ(parseMeaning("TANGENT", true)->attribute, AttributeRole::Tangent);
  EXPECT_FALSE(parseMeaning("WORLD", true));
  EXPECT_FALSE(parseMeaning("WORLD 2", false));
  EXPECT_FALSE(parseMeaning("SHININESS", false));
  // The clustered path's own inputs are named in messages, not in RM.txt.
  EXPECT_EQ(meaningName(UniformRole::ClusterLists), "CLUSTER_LISTS");
  EXPECT_FALSE(parseMeaning("CLUSTER_LISTS", false));
  // Every other meaning named in the list parses back to itself.
  for (UniformRole r = UniformRole::WorldViewProjection; r != UniformRole::ClusterLists;
       r = static_cast<UniformRole>(static_cast<int>(r) + 1)) {
    const std::optional<ParsedMeaning> m = parseMeaning(meaningName(r, 1), false);
    ASSERT_TRUE(m) << meaningName(r, 1);
    EXPECT_EQ(m->uniform, r);
  }
}

}  // namespace
}  // namespace phong
