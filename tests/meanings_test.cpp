// The table of uniform meanings: each row complete and consistent with the binding rules, its
// RM.txt name and exact aliases unique, its value read from the values of its scope.
#include "scene/meanings.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "scene/shader_binding.h"
#include "scene/uniforms.h"

namespace phong {
namespace {

// Whether [p, p + n) lies inside the object `o`.
template <typename T>
bool inside(const float* p, int n, const T& o) {
  const auto* begin = reinterpret_cast<const char*>(&o);
  const auto* at = reinterpret_cast<const char*>(p);
  return at >= begin && at + n * sizeof(float) <= begin + sizeof(T);
}

ShaderKind shaderKind(bool effect) { return effect ? ShaderKind::Effect : ShaderKind::Scene; }

// A GLSL type the shape takes, for binding an alias.
InputType typeFor(Shape shape) {
  switch (shape) {
    case Shape::Mat4:
      return InputType::Mat4;
    case Shape::Mat3:
      return InputType::Mat3;
    case Shape::Vector:
      return InputType::Vec3;
    case Shape::Scalar:
      return InputType::Float;
    case Shape::Sampler2D:
      return InputType::Sampler2D;
    case Shape::SamplerCube:
      return InputType::SamplerCube;
    case Shape::USampler2D:
    case Shape::ShadowArray:
      return InputType::OtherSampler;
  }
  return InputType::Other;
}

TEST(Meanings, OneRowPerRoleInTheEnumsOrder) {
  ASSERT_EQ(meanings().size(), static_cast<size_t>(UniformRole::Unknown));
  for (size_t i = 0; i < meanings().size(); ++i) {
    EXPECT_EQ(static_cast<size_t>(meanings()[i].role), i) << meanings()[i].name;
    EXPECT_EQ(&meaningOf(meanings()[i].role), &meanings()[i]);
  }
}

TEST(Meanings, EveryMeaningHasANameAShapeAScopeAndAValueOrATexture) {
  for (const Meaning& m : meanings()) {
    ASSERT_NE(m.name, nullptr);
    EXPECT_FALSE(std::string(m.name).empty());
    if (isSamplerShape(m.shape)) {
      // Its texture is bound by the renderer.
      EXPECT_EQ(m.value, nullptr) << m.name;
      EXPECT_EQ(m.lightValue, nullptr) << m.name;
      EXPECT_NE(m.scope, Scope::Light) << m.name;
    } else if (m.scope == Scope::Light) {
      EXPECT_EQ(m.value, nullptr) << m.name;
      EXPECT_NE(m.lightValue, nullptr) << m.name;
    } else {
      EXPECT_NE(m.value, nullptr) << m.name;
      EXPECT_EQ(m.lightValue, nullptr) << m.name;
    }
  }
}

TEST(Meanings, ValuesHaveTheirShapeAndComeFromTheirScope) {
  FrameUniforms frame;
  frame.lights.resize(3);
  PassUniforms pass;
  ObjectUniforms object;
  const std::vector<int> lights{2, 0};
  object.lights = lights;
  object.shadowMatrices.assign(32, 1.0f);  // two maps
  object.shadowInfo.assign(8, 1.0f);
  EffectUniforms effect;
  effect.data = {5.0f, 0.1f, 500.0f, 15.0f, 5.0f};
  const UniformValues values{frame, pass, object, effect};
  std::set<const float*> seen;
  for (const Meaning& m : meanings()) {
    if (isSamplerShape(m.shape)) continue;
    const UniformValue v = m.value ? m.value(values) : m.lightValue(frame.lights[1]);
    ASSERT_NE(v.data, nullptr) << m.name;
    EXPECT_TRUE(seen.insert(v.data).second) << m.name << " reads another meaning's value";
    switch (m.shape) {
      case Shape::Mat4:
        EXPECT_EQ(v.kind, UniformValue::Kind::Mat4) << m.name;
        EXPECT_EQ(v.components, 16) << m.name;
        break;
      case Shape::Mat3:
        EXPECT_EQ(v.kind, UniformValue::Kind::Mat3) << m.name;
        EXPECT_EQ(v.components, 9) << m.name;
        break;
      case Shape::Vector:
        EXPECT_EQ(v.kind, UniformValue::Kind::Floats) << m.name;
        if (takesArray(m.role)) {  // the shadows' per map values: vec4s, two maps of them
          EXPECT_EQ(v.elementSize, 4) << m.name;
          EXPECT_EQ(v.components % 8, 0) << m.name;
          break;
        }
        EXPECT_GE(v.components, 2) << m.name;
        EXPECT_LE(v.components, 4) << m.name;
        break;
      default:
        EXPECT_EQ(v.kind, UniformValue::Kind::Floats) << m.name;
        // EFFECT_DATA k: every number, the slot's index picks.
        EXPECT_EQ(v.components, takesIndex(m.role) ? 5 : 1) << m.name;
    }
    switch (m.scope) {
      case Scope::Frame:
        EXPECT_TRUE(inside(v.data, v.components, frame)) << m.name;
        break;
      case Scope::Pass:
        EXPECT_TRUE(inside(v.data, v.components, pass)) << m.name;
        break;
      case Scope::Object:
        // LIGHT_POSITION: the object's first light's.
        EXPECT_TRUE(
            inside(v.data, v.components, object) ||
            (m.role == UniformRole::LightPosition && inside(v.data, v.components, frame.lights[2])) ||
            v.data == object.shadowMatrices.data() || v.data == object.shadowInfo.data())
            << m.name;
        break;
      case Scope::Light:
        EXPECT_TRUE(inside(v.data, v.components, frame.lights[1])) << m.name;
        break;
      case Scope::Effect:
        EXPECT_TRUE(inside(v.data, v.components, effect) || v.data == effect.data.data())
            << m.name;
        break;
    }
  }
}

TEST(Meanings, LightPositionWithoutLightsIsZero) {
  FrameUniforms frame;
  PassUniforms pass;
  ObjectUniforms object;
  EffectUniforms effect;
  const UniformValue v =
      meaningOf(UniformRole::LightPosition).value({frame, pass, object, effect});
  ASSERT_EQ(v.components, 3);
  EXPECT_EQ(v.data[0], 0.0f);
  EXPECT_EQ(v.data[1], 0.0f);
  EXPECT_EQ(v.data[2], 0.0f);
}

TEST(Meanings, NoAliasIsListedTwiceAndEachBindsExactly) {
  std::set<std::string> aliases;
  for (const Meaning& m : meanings())
    for (const char* a : m.aliases) {
      EXPECT_TRUE(aliases.insert(a).second) << a << " listed twice";
      EXPECT_EQ(meaningByAlias(a), &m) << a;
      const std::vector<ShaderInput> uniforms{{a, typeFor(m.shape), 1, 0}};
      const bool effect = m.scope == Scope::Effect;
      const ShaderBindings b = bindShaderInputs(uniforms, {}, {}, shaderKind(effect));
      ASSERT_EQ(b.uniforms.size(), 1u);
      EXPECT_EQ(b.uniforms[0].role, m.role) << a << ": " << b.uniforms[0].why;
      EXPECT_EQ(b.uniforms[0].rule, BindRule::Exact) << a;
      // An effect's meaning is never a scene shader's, nor an object's an effect shader's.
      if (effect || m.scope == Scope::Object || m.scope == Scope::Light) {
        const ShaderBindings other = bindShaderInputs(uniforms, {}, {}, shaderKind(!effect));
        EXPECT_NE(other.uniforms[0].role, m.role) << a;
      }
    }
  EXPECT_EQ(meaningByAlias("u_notAMeaning"), nullptr);
}

TEST(Meanings, EveryRmNameParsesBackAndEngineNamesDoNot) {
  std::set<std::string> names;
  const std::string list = meaningList(false);
  for (const Meaning& m : meanings()) {
    EXPECT_TRUE(names.insert(m.name).second) << m.name << " named twice";
    const auto parsed = parseMeaning(m.name, false);
    // Each record lists the meanings its kind of shader takes.
    const std::string kindList = meaningList(false, shaderKind(m.scope == Scope::Effect));
    const bool listed =
        (", " + kindList + ",").find(", " + std::string(m.name) + (takesIndex(m.role) ? " k," : ",")) !=
        std::string::npos;
    if (m.engineOnly) {
      EXPECT_FALSE(parsed) << m.name;
      EXPECT_FALSE(listed) << m.name;
      EXPECT_EQ(meaningName(m.role), m.name);
      continue;
    }
    EXPECT_TRUE(listed) << m.name << " missing from " << kindList;
    ASSERT_TRUE(parsed) << m.name;
    EXPECT_EQ(parsed->uniform, m.role) << m.name;
    EXPECT_EQ(parsed->index, 0) << m.name;
    if (takesIndex(m.role)) {
      const auto second = parseMeaning(std::string(m.name) + " 2", false);
      ASSERT_TRUE(second) << m.name;
      EXPECT_EQ(second->uniform, m.role);
      EXPECT_EQ(second->index, 2);
      EXPECT_EQ(meaningName(m.role, 2), std::string(m.name) + " 2");
    } else {
      EXPECT_FALSE(parseMeaning(std::string(m.name) + " 2", false)) << m.name;
      EXPECT_EQ(meaningName(m.role), m.name);
    }
  }
  const auto none = parseMeaning("NONE", false);
  ASSERT_TRUE(none);
  EXPECT_EQ(none->uniform, UniformRole::Unknown);
  EXPECT_EQ(list.substr(list.size() - 6), ", NONE");
}

TEST(Meanings, LightScopeIsExactlyTheLightFields) {
  const std::set<UniformRole> lightFields{
      UniformRole::LightType,          UniformRole::LightPosDir,        UniformRole::LightColor,
      UniformRole::LightSpecularColor, UniformRole::LightSpotDirection, UniformRole::LightSpotCos,
      UniformRole::LightRange,         UniformRole::LightIsDirectional};
  std::set<UniformRole> lightScope;
  for (const Meaning& m : meanings()) {
    if (m.scope == Scope::Light) lightScope.insert(m.role);
    EXPECT_EQ(isLightField(m.role), m.scope == Scope::Light) << m.name;
  }
  EXPECT_EQ(lightScope, lightFields);
  EXPECT_FALSE(isLightField(UniformRole::Unknown));
  EXPECT_FALSE(isLightField(UniformRole::LightPosition));  // the first light's, for the object
}

}  // namespace
}  // namespace phong
