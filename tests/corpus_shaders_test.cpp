// Course shaders from the corpus, bound by meaning: every input their own program set (as each
// entry's SOURCE.md lists it) gets that meaning, and a scene drawn with such a shader is the same
// picture as with a copy whose names the test rewrote to the engine's own.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "formats/writers.h"
#include "gpu/program.h"
#include "probe.h"
#include "support.h"

namespace phong::test {
namespace {

const std::filesystem::path kCorpus = PHONG_CORPUS_DIR;

struct Expected {
  UniformRole role;
  int index = 0;
};

struct CorpusShader {
  std::string entry, vs, fs;  // paths inside the entry
  std::map<std::string, Expected> uniforms;
};

// From "What the original program sets" of each SOURCE.md.
const std::vector<CorpusShader> kShaders = {
    {"xinbat007__TrainingFramework",
     "Resources/Shaders/TerrainVS.vs",
     "Resources/Shaders/TerrainFS.fs",
     {{"u_mvpMatrix", {UniformRole::WorldViewProjection}},
      {"u_maModel", {UniformRole::World}},
      {"u_cameraPos", {UniformRole::CameraPosition}},
      {"u_BlendMap", {UniformRole::Texture, 0}},
      {"u_Texture1", {UniformRole::Texture, 1}},
      {"u_Texture2", {UniformRole::Texture, 2}},
      {"u_Texture3", {UniformRole::Texture, 3}},
      {"u_fogStart", {UniformRole::FogStart}},
      {"u_fogLength", {UniformRole::FogRange}}}},
    {"xinbat007__TrainingFramework",
     "Resources/Shaders/ReflectionVS.vs",
     "Resources/Shaders/ReflectionFS.fs",
     {{"u_mvpMatrix", {UniformRole::WorldViewProjection}},
      {"u_maWorld", {UniformRole::World}},
      {"u_cameraPos", {UniformRole::CameraPosition}},
      {"u_samplerCubeMap", {UniformRole::CubeTexture, 0}}}},
    {"xinbat007__TrainingFramework",
     "Resources/Shaders/FireVS.vs",
     "Resources/Shaders/FireFS.fs",
     {{"u_mvpMatrix", {UniformRole::WorldViewProjection}},
      {"u_BlendMap", {UniformRole::Texture, 0}},
      {"u_Texture1", {UniformRole::Texture, 1}},
      {"u_Texture2", {UniformRole::Texture, 2}},
      {"u_Time", {UniformRole::Time}}}},
    {"xinbat007__TrainingFramework",
     "Resources/Shaders/TextureShaderVS.vs",
     "Resources/Shaders/TextureShaderFS.fs",
     {{"u_mvpMatrix", {UniformRole::WorldViewProjection}},
      {"u_Texture1", {UniformRole::Texture, 0}}}},
    {"xinbat007__TrainingFramework",
     "Resources/Shaders/PointSpecularLightVS.vs",
     "Resources/Shaders/PointSpecularLightFS.fs",
     {{"u_mvpMatrix", {UniformRole::WorldViewProjection}},
      {"u_maModel", {UniformRole::World}},
      {"u_cameraPos", {UniformRole::CameraPosition}},
      {"light_position", {UniformRole::LightPosition}},
      {"light_ambient", {UniformRole::AmbientColor}},
      {"light_diffuse", {UniformRole::LightColor}},
      {"light_specular", {UniformRole::LightSpecularColor}},
      {"material_shininess", {UniformRole::SpecularPower}}}},
    // The program bound texture ID 39 to u_normalMap whatever the object listed; by meaning it
    // is the object's texture after its colour texture.
    {"xinbat007__TrainingFramework",
     "Resources/Shaders/NormalMappingVS.vs",
     "Resources/Shaders/NormalMappingFS.fs",
     {{"u_Texture1", {UniformRole::Texture, 0}}, {"u_normalMap", {UniformRole::Texture, 1}}}},
    {"omyto__tbod",
     "Resources/Shaders/PhongLightingVS.vs",
     "Resources/Shaders/PhongLightingFS.fs",
     {{"u_WVP", {UniformRole::WorldViewProjection}},
      {"u_W", {UniformRole::World}},
      {"u_posCamW", {UniformRole::CameraPosition}},
      {"u_ambientColor", {UniformRole::AmbientColor}},
      {"u_ambientWeight", {UniformRole::AmbientWeight}},
      {"u_light[0].color", {UniformRole::LightColor}},
      {"u_light[4].color", {UniformRole::LightColor}},
      {"u_light[0].position", {UniformRole::LightPosDir}},
      {"u_light[2].isDirection", {UniformRole::LightIsDirectional}},
      {"u_texture0", {UniformRole::Texture, 0}}}},
    {"omyto__tbod",
     "Resources/Shaders/TerrainVS.vs",
     "Resources/Shaders/TerrainFS.fs",
     {{"u_WVP", {UniformRole::WorldViewProjection}},
      {"u_texture0", {UniformRole::Texture, 0}},
      {"u_texture4", {UniformRole::Texture, 4}},
      {"u_posCamW", {UniformRole::CameraPosition}},
      {"fogColor", {UniformRole::FogColor}},
      {"fogStart", {UniformRole::FogStart}},
      {"fogRange", {UniformRole::FogRange}}}},
    {"hungnguyenmanhGL__3DTrainingFramework",
     "Resources/Shaders/TriangleShaderVS.vs",
     "Resources/Shaders/TriangleShaderFS.fs",
     {{"u_Model", {UniformRole::World}},
      {"u_View", {UniformRole::View}},
      {"u_Projection", {UniformRole::Projection}},
      {"u_texture", {UniformRole::Texture, 0}}}},
};

Shader readShader(const CorpusShader& c) {
  Shader s;
  s.vsPath = (kCorpus / c.entry / c.vs).string();
  s.fsPath = (kCorpus / c.entry / c.fs).string();
  s.vsSource = readFile(s.vsPath);
  s.fsSource = readFile(s.fsPath);
  return s;
}

class CorpusShaders : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(kCorpus)) GTEST_SKIP() << "corpus missing: " << kCorpus;
    std::string error;
    context_ = GlContext::createHeadless(8, 8, error);
    ASSERT_TRUE(context_) << "no headless OpenGL ES context: " << error;
  }
  std::optional<GlContext> context_;
};

TEST_F(CorpusShaders, EveryInputTheirProgramSetHasItsMeaning) {
  for (const CorpusShader& c : kShaders) {
    SCOPED_TRACE(c.entry + " " + c.vs + " + " + c.fs);
    Diagnostics d;
    std::optional<ShaderProgram> p = ShaderProgram::build(readShader(c), d);
    ASSERT_TRUE(p) << format(d);
    for (const auto& entry : c.uniforms) {
      const std::string& name = entry.first;
      const Expected& want = entry.second;
      const auto& all = p->bindings().uniforms;
      const auto b = std::find_if(all.begin(), all.end(),
                                  [&](const UniformBinding& u) { return u.input.name == name; });
      ASSERT_NE(b, all.end()) << name << " is not active";
      EXPECT_EQ(b->role, want.role) << name << ": " << meaningName(b->role, b->index) << ", "
                                    << ruleName(b->rule) << " " << b->why;
      EXPECT_EQ(b->index, want.index) << name;
    }
    // None of those is reported as left unset.
    for (const auto& [name, want] : c.uniforms)
      EXPECT_EQ(format(d).find("'" + name + "' is left unset"), std::string::npos) << format(d);
  }
}

// The same corpus shader with its names rewritten to the engine's exact ones.
std::string renamed(std::string source, const std::map<std::string, std::string>& names) {
  for (const auto& [from, to] : names)
    source = std::regex_replace(source, std::regex("\\b" + from + "\\b"), to);
  return source;
}

class CorpusShaderPictures : public HeadlessScene {
 protected:
  CorpusShaderPictures() : HeadlessScene(96, "corpus shader picture") {}

  // A plane with four textures of different colours, a cube texture, fog, and a point light,
  // drawn with the shader pair at `vs` / `fs` (copied into the scene's folder).
  Pixels draw(const std::string& vs, const std::string& fs, const std::string& warning) {
    const std::filesystem::path d = dir_.path();
    writeFile(d / "plane.nfg", writeNfg(planeMesh(2.0f)));
    const glm::u8vec4 colours[] = {{200, 60, 40, 255},
                                   {40, 180, 60, 255},
                                   {50, 70, 220, 255},
                                   {230, 210, 40, 255},
                                   {120, 30, 160, 255}};
    for (int i = 0; i < 5; ++i)
      writeImage(d / ("t" + std::to_string(i) + ".tga"), flatImage(colours[i]));
    writeFile(d / "a.vs", vs);
    writeFile(d / "a.fs", fs);
    std::ofstream rm(d / "RM.txt");
    rm << "#Models: 1\nID 0\nFILE plane.nfg\n\n#2D Textures: 5\n";
    for (int i = 0; i < 5; ++i) rm << "ID " << i << "\nFILE t" << i << ".tga\nTILING REPEAT\n";
    rm << "\n#Cube Textures: 1\nID 0\n";
    for (const char* face : {"RIGHT", "LEFT", "TOP", "BOTTOM", "FRONT", "BACK"})
      rm << face << " t" << (face[0] == 'T' ? 3 : 1) << ".tga\n";
    rm << "\n#Shaders: 1\nID 0\nVS a.vs\nFS a.fs\nSTATES 1\nSTATE DEPTH_TEST\n";
    rm.close();
    std::ofstream sm(d / "SM.txt");
    sm << "#Objects: 1\nID 0\nMODEL 0\nTEXTURES 5\n";
    for (int i = 0; i < 5; ++i) sm << "TEXTURE " << i << "\n";
    sm << "CUBETEXTURES 1\nCUBETEX 0\nSHADER 0\nLIGHTS 1\nLIGHT 0\nPOSITION 0.0, 0.0, 0.0\n"
          "ROTATION 0.0, 0.3, 0.0\nSCALE 1.0, 1.0, 1.0\n";
    writeLightsBlock(sm, glm::vec3(0.3f, 0.3f, 0.4f), 0.3f,
                     {"POS/DIR 0.5, 1.0, 0.5\nTYPE POINT\nCOLOR 1.0, 0.9, 0.8"});
    writeCameraBlock(sm, 0.9f, glm::vec3(0.0f, 2.5f, 3.0f), glm::vec3(0.0f, 0.0f, 0.0f));
    writeFogBlock(sm, Fog{glm::vec3(0.6f, 0.7f, 0.8f), 2.0f, 4.0f});
    sm.close();
    expectedWarning_ = warning;
    const ::testing::AssertionResult ok = loadAndUpload(d / "SM.txt");
    if (!ok) ADD_FAILURE() << ok.message();
    return ok ? render(1.5) : Pixels{};
  }

  void expectSamePicture(const std::string& entry, const std::string& vs, const std::string& fs,
                         const std::map<std::string, std::string>& names,
                         const std::string& warning = {}) {
    if (!std::filesystem::is_directory(kCorpus)) GTEST_SKIP() << "corpus missing: " << kCorpus;
    const std::string vsText = readFile(kCorpus / entry / vs);
    const std::string fsText = readFile(kCorpus / entry / fs);
    const Pixels byMeaning = draw(vsText, fsText, warning);
    const Pixels byName = draw(renamed(vsText, names), renamed(fsText, names), warning);
    ASSERT_EQ(byMeaning.rgba.size(), byName.rgba.size());
    ASSERT_FALSE(byName.rgba.empty());
    int differ = 0, lit = 0;
    for (size_t i = 0; i < byName.rgba.size(); i += 4) {
      differ += std::memcmp(&byName.rgba[i], &byMeaning.rgba[i], 4) != 0;
      lit += byName.rgba[i] + byName.rgba[i + 1] + byName.rgba[i + 2] > 30;
    }
    EXPECT_EQ(differ, 0) << "of " << byName.rgba.size() / 4 << " pixels";
    EXPECT_GT(lit, 1000) << "the renamed shader draws almost nothing: the comparison says little";
  }
};

TEST_F(CorpusShaderPictures, XinbatTerrainAsWithTheEnginesNames) {
  expectSamePicture("xinbat007__TrainingFramework", "Resources/Shaders/TerrainVS.vs",
                    "Resources/Shaders/TerrainFS.fs",
                    {{"u_mvpMatrix", "u_WVP"},
                     {"u_maModel", "u_W"},
                     {"u_cameraPos", "u_posCamW"},
                     {"u_BlendMap", "u_texture0"},
                     {"u_Texture1", "u_texture1"},
                     {"u_Texture2", "u_texture2"},
                     {"u_Texture3", "u_texture3"},
                     {"u_fogLength", "u_fogRange"}});
}

TEST_F(CorpusShaderPictures, HungnguyenSeparateMatricesAsWithTheEnginesNames) {
  expectSamePicture("hungnguyenmanhGL__3DTrainingFramework",
                    "Resources/Shaders/TriangleShaderVS.vs",
                    "Resources/Shaders/TriangleShaderFS.fs",
                    {{"u_Model", "u_W"}, {"u_View", "u_V"}, {"u_Projection", "u_P"}});
}

TEST_F(CorpusShaderPictures, OmytoTerrainFogAsWithTheEnginesNames) {
  expectSamePicture("omyto__tbod", "Resources/Shaders/TerrainVS.vs",
                    "Resources/Shaders/TerrainFS.fs",
                    {{"fogStart", "u_fogStart"}, {"fogRange", "u_fogRange"}});
}

// A whole corpus scene, drawn as its files are and as a copy whose shaders the test rewrote to the
// engine's names: the same picture.
class CorpusScenePictures : public HeadlessScene {
 protected:
  CorpusScenePictures() : HeadlessScene(160, "corpus scene picture") {}

  Pixels draw(const std::filesystem::path& root, const std::string& sm, const std::string& rm,
              const std::string& base) {
    LoadOptions o;
    o.sm = root / sm;
    o.rm = root / rm;
    o.bases = {root / base};
    o.engineShaders = kEngineShaders;
    Diagnostics d;
    scene_ = loadScene(o, d);
    if (!scene_) {
      ADD_FAILURE() << format(d);
      return {};
    }
    renderer_ = Renderer::create(*scene_, d);
    if (!renderer_) {
      ADD_FAILURE() << format(d);
      return {};
    }
    return render(0.5);
  }

  // A shader file of the entry and the names the test rewrites in it.
  struct Rewrite {
    std::string file;
    std::map<std::string, std::string> names;
  };

  void expectSamePicture(const std::string& entry, const std::string& sm, const std::string& rm,
                         const std::string& base, const std::vector<Rewrite>& rewrites) {
    const std::filesystem::path original = kCorpus / entry;
    if (!std::filesystem::is_directory(original)) GTEST_SKIP() << "corpus missing: " << original;
    const std::filesystem::path copy = dir_.path() / "copy";
    std::filesystem::copy(original, copy, std::filesystem::copy_options::recursive);
    for (const Rewrite& r : rewrites)
      writeFile(copy / r.file, renamed(readFile(copy / r.file), r.names));
    const Pixels byMeaning = draw(original, sm, rm, base);
    const Pixels byName = draw(copy, sm, rm, base);
    ASSERT_FALSE(byName.rgba.empty());
    ASSERT_EQ(byMeaning.rgba.size(), byName.rgba.size());
    int differ = 0, drawn = 0;
    const glm::vec3 clear = kClearColour * 255.0f;
    for (size_t i = 0; i < byName.rgba.size(); i += 4) {
      differ += std::memcmp(&byName.rgba[i], &byMeaning.rgba[i], 4) != 0;
      drawn += std::abs(byName.rgba[i] - clear.r) > 2.0f ||
               std::abs(byName.rgba[i + 1] - clear.g) > 2.0f;
    }
    EXPECT_EQ(differ, 0) << "of " << byName.rgba.size() / 4 << " pixels";
    EXPECT_GT(drawn, 200) << "the renamed scene draws almost nothing: the comparison says little";
  }
};

TEST_F(CorpusScenePictures, HungnguyenSm1AsWithTheEnginesNames) {
  const std::map<std::string, std::string> names = {
      {"u_Model", "u_W"}, {"u_View", "u_V"}, {"u_Projection", "u_P"}};
  expectSamePicture("hungnguyenmanhGL__3DTrainingFramework", "Resources/SM1.txt",
                    "Resources/RM1.txt", "TrainingFramework",
                    {{"Resources/Shaders/TriangleShaderVS.vs", names}});
}

TEST_F(CorpusScenePictures, GameGlAsWithTheEnginesNames) {
  expectSamePicture("precision19__Game-GL", "TrainingFramework/Managers/SM.txt",
                    "TrainingFramework/Managers/RM.txt", ".",
                    {{"TrainingFramework/Shaders/Skybox.fs", {{"u_texture", "u_cubeTexture"}}}});
}

TEST_F(CorpusScenePictures, Kien3DTrainingAsWithTheEnginesNames) {
  expectSamePicture("precision19__Kien_3D_Training", "Resources/SM.txt", "Resources/RM.txt",
                    "ResourcesPacket",
                    {{"Resources/Shaders/Skybox.fs", {{"u_samplerCubeMap", "u_cubeTexture"}}}});
}

TEST_F(CorpusScenePictures, Nhan1989AsWithTheEnginesNames) {
  const std::map<std::string, std::string> cube = {{"u_texture0", "u_cubeTexture"}};
  expectSamePicture("Nhan1989__SimpleOpenGLESFramework", "Resources/SM.txt", "Resources/RM.txt",
                    ".",
                    {{"Resources/Shaders/SkyboxFS.fs", cube},
                     {"Resources/Shaders/ReflectionFS.fs", cube},
                     {"Resources/Shaders/Water.fs", {{"uTextureCube0", "u_cubeTexture"}}}});
}

}  // namespace
}  // namespace phong::test
