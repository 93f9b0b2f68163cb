// The shader interface's guesses for names seen in real course shaders: samplers by type and
// trailing number, camera, fog and light aliases, and shadow-map inputs the engine cannot feed.
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "gpu/context.h"
#include "gpu/program.h"

namespace {

const char* kVs =
    "attribute vec3 a_posL;\n"
    "attribute vec2 a_uv;\n"
    "uniform mat4 u_WVP;\n"
    "varying vec2 v_uv;\n"
    "void main() { v_uv = a_uv; gl_Position = u_WVP * vec4(a_posL, 1.0); }\n";

class ShaderNames : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    context_ = phong::GlContext::createHeadless(8, 8, error);
    ASSERT_TRUE(context_) << "no headless OpenGL ES context: " << error;
  }
  void TearDown() override {
    program_.reset();
    context_.reset();
  }

  // Builds kVs with a fragment shader of `declarations` (one per line) whose main uses `use`.
  void build(const std::string& declarations, const std::string& use) {
    phong::Shader s;
    s.vsPath = "names.vs";
    s.fsPath = "names.fs";
    s.vsSource = kVs;
    s.fsSource = "precision mediump float;\nvarying vec2 v_uv;\n" + declarations +
                 "void main() { gl_FragColor = " + use + "; }\n";
    program_ = phong::ShaderProgram::build(s, diags_);
    ASSERT_TRUE(program_) << phong::format(diags_);
    text_ = phong::format(diags_);
  }

  const phong::UniformSlot* slot(const std::string& name) const {
    for (const phong::UniformSlot& u : program_->uniforms())
      if (u.name == name) return &u;
    return nullptr;
  }

  std::optional<phong::GlContext> context_;
  std::optional<phong::ShaderProgram> program_;
  phong::Diagnostics diags_;
  std::string text_;
};

TEST_F(ShaderNames, AnyNamedSamplerCubeIsTheObjectsCubeTexture) {
  build("uniform samplerCube u_samplerCubeMap;\nuniform samplerCube uTextureCube1;\n",
        "textureCube(u_samplerCubeMap, vec3(v_uv, 1.0)) + textureCube(uTextureCube1, vec3(1.0))");
  const phong::UniformSlot* a = slot("u_samplerCubeMap");
  const phong::UniformSlot* b = slot("uTextureCube1");
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->role, phong::UniformRole::CubeTexture);
  EXPECT_EQ(a->index, 0);  // by order: the cube that numbered samplers leave
  EXPECT_EQ(b->role, phong::UniformRole::CubeTexture);
  EXPECT_EQ(b->index, 1);  // by its number
  EXPECT_NE(a->unit, b->unit);
  EXPECT_EQ(diags_.warningCount(), 0u) << text_;
}

TEST_F(ShaderNames, UTextureDeclaredAsSamplerCubeIsTheCubeTexture) {
  build("uniform samplerCube u_texture;\n", "textureCube(u_texture, vec3(v_uv, 1.0))");
  const phong::UniformSlot* u = slot("u_texture");
  ASSERT_TRUE(u);
  EXPECT_EQ(u->role, phong::UniformRole::CubeTexture);
  EXPECT_EQ(diags_.warningCount(), 0u) << text_;
}

TEST_F(ShaderNames, SamplersByNumberThenByDeclarationOrder) {
  build("uniform sampler2D u_s_texture;\nuniform sampler2D text2;\nuniform sampler2D mask;\n",
        "texture2D(u_s_texture, v_uv) + texture2D(text2, v_uv) + texture2D(mask, v_uv)");
  const phong::UniformSlot* first = slot("u_s_texture");
  const phong::UniformSlot* second = slot("text2");
  const phong::UniformSlot* other = slot("mask");
  ASSERT_TRUE(first && second && other);
  EXPECT_EQ(first->role, phong::UniformRole::Texture);
  EXPECT_EQ(first->index, 0);
  EXPECT_EQ(second->role, phong::UniformRole::Texture);
  EXPECT_EQ(second->index, 2);
  EXPECT_EQ(second->unit, 2);
  // 'mask' names nothing: it takes the texture the others leave, 1.
  EXPECT_EQ(other->role, phong::UniformRole::Texture);
  EXPECT_EQ(other->index, 1);
  EXPECT_EQ(other->unit, 1);
  EXPECT_EQ(diags_.warningCount(), 0u) << text_;
}

TEST_F(ShaderNames, ShadowMapInputsAreBoundAndOtherLightTransformsWarned) {
  build("uniform sampler2D u_ShadowMap;\nuniform mat4 u_LightSpaceMatrix;\nuniform mat4 u_lightView;\n",
        "texture2D(u_ShadowMap, v_uv) + u_LightSpaceMatrix * u_lightView * vec4(1.0)");
  EXPECT_EQ(slot("u_ShadowMap")->role, phong::UniformRole::ShadowMap);
  EXPECT_EQ(slot("u_LightSpaceMatrix")->role, phong::UniformRole::LightSpaceMatrix);
  EXPECT_EQ(slot("u_lightView"), nullptr);
  EXPECT_NE(text_.find("names.fs:5:14: warning: uniform 'u_lightView' is left unset: a light's "
                       "transform other than its projection times its view"),
            std::string::npos)
      << text_;
  EXPECT_EQ(text_.find("'u_ShadowMap'"), std::string::npos) << text_;
  EXPECT_EQ(text_.find("'u_LightSpaceMatrix'"), std::string::npos) << text_;
}

TEST_F(ShaderNames, AnUnsetMatrixIsAWarningWithTheFix) {
  build("uniform mat4 u_matT;\n", "u_matT * vec4(1.0)");
  EXPECT_EQ(slot("u_matT"), nullptr);
  EXPECT_NE(text_.find("names.fs:3:14: warning: uniform 'u_matT' is left unset: its words name "
                       "nothing the engine sets (if it is one the engine has, say which in shader "
                       "0's record of RM.txt: UNIFORM u_matT <MEANING>"),
            std::string::npos)
      << text_;
}

TEST_F(ShaderNames, StructArrayMembersAreLightFieldsPerElement) {
  build("struct L { vec4 color; vec3 position; bool isDirection; };\nuniform L u_light[3];\n",
        "u_light[0].color + u_light[1].color + u_light[2].color + vec4(u_light[0].position + "
        "u_light[1].position + u_light[2].position, float(u_light[0].isDirection || "
        "u_light[1].isDirection || u_light[2].isDirection))");
  for (int i = 0; i < 3; ++i) {
    const std::string e = "u_light[" + std::to_string(i) + "].";
    ASSERT_TRUE(slot(e + "color") && slot(e + "position") && slot(e + "isDirection")) << i;
    EXPECT_EQ(slot(e + "color")->role, phong::UniformRole::LightColor);
    EXPECT_EQ(slot(e + "color")->element, i);
    EXPECT_EQ(slot(e + "position")->role, phong::UniformRole::LightPosDir);
    EXPECT_EQ(slot(e + "isDirection")->role, phong::UniformRole::LightIsDirectional);
  }
  EXPECT_EQ(program_->maxLights(), 3);
  EXPECT_EQ(diags_.warningCount(), 0u) << text_;
}

TEST_F(ShaderNames, AttributesByWords) {
  phong::Shader s;
  s.vsPath = "names.vs";
  s.fsPath = "names.fs";
  s.vsSource =
      "attribute vec3 inPosition;\nattribute vec2 a_texCoord;\nattribute vec3 aNormalL;\n"
      "attribute vec4 a_color;\nvarying vec4 v;\n"
      "void main() { v = vec4(a_texCoord, aNormalL.x, a_color.x); gl_Position = "
      "vec4(inPosition, 1.0); }\n";
  s.fsSource = "precision mediump float;\nvarying vec4 v;\nvoid main() { gl_FragColor = v; }\n";
  program_ = phong::ShaderProgram::build(s, diags_);
  ASSERT_TRUE(program_) << phong::format(diags_);
  const std::string text = phong::format(diags_);
  EXPECT_GE(program_->attribute(phong::AttributeRole::Position), 0);
  EXPECT_GE(program_->attribute(phong::AttributeRole::Uv), 0);
  EXPECT_GE(program_->attribute(phong::AttributeRole::Normal), 0);
  EXPECT_EQ(diags_.warningCount(), 1u) << text;
  EXPECT_NE(text.find("names.vs:4:16: warning: attribute 'a_color' is not fed: meshes carry no "
                      "vertex colours"),
            std::string::npos)
      << text;
}

TEST_F(ShaderNames, CameraFogAndLightAliases) {
  build(
      "uniform vec3 viewPos;\nuniform vec4 fogColor;\nuniform vec3 u_lightPosition;\n"
      "uniform vec3 u_color;\n",
      "vec4(viewPos + u_lightPosition + u_color, 1.0) + fogColor");
  EXPECT_EQ(slot("viewPos")->role, phong::UniformRole::CameraPosition);
  EXPECT_EQ(slot("fogColor")->role, phong::UniformRole::FogColor);
  EXPECT_EQ(slot("u_lightPosition")->role, phong::UniformRole::LightPosition);
  // A single u_color is the first light's colour (LightFS.fs of a light marker).
  EXPECT_EQ(slot("u_color")->role, phong::UniformRole::LightColor);
  EXPECT_EQ(diags_.warningCount(), 0u) << text_;
}

}  // namespace
