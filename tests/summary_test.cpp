// `phong check`: the summary a user reads to see how each object is drawn, and its options.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support.h"

namespace {

using phong::test::runCommand;
using phong::test::shellQuote;
using phong::test::writeFile;

// A scene in `dir`: model 0 (m.nfg, one triangle), shader 0 (s.vs, s.fs) and object 0 drawn
// with them, its further lines `sm`.
void writeScene(const phong::test::TempDir& dir, const std::string& sm,
                const std::string& fs = "void main() { gl_FragColor = vec4(1.0); }\n") {
  phong::NfgMesh mesh;
  mesh.vertices.resize(3);
  mesh.indices = {0, 1, 2};
  writeFile(dir / "m.nfg", phong::writeNfg(mesh));
  writeFile(dir / "s.vs",
            "attribute vec3 a_posL;\nvoid main() { gl_Position = vec4(a_posL, 1.0); }\n");
  writeFile(dir / "s.fs", fs);
  writeFile(dir / "RM.txt", "#Models\nID 0\nFILE m.nfg\n#Shaders\nID 0\nVS s.vs\nFS s.fs\n");
  writeFile(dir / "SM.txt", "#Objects: 1\nID 0\nMODEL 0\nSHADER 0\n" + sm);
}

std::string check(const phong::test::TempDir& dir) {
  return shellQuote(PHONG_BINARY) + " check " + shellQuote((dir / "SM.txt").string());
}

TEST(CheckSummary, NamesEachObjectsShaderAndParameters) {
  const std::filesystem::path sm =
      std::filesystem::path(PHONG_SOURCE_DIR) / "scenes" / "tarea10" / "SM.txt";
  const auto r = runCommand(shellQuote(PHONG_BINARY) + " check " + shellQuote(sm.string()));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* line :
       {"shader 1: sky.vs + sky.fs", "shader 4: glass.vs + glass.fs",
        "lights: 0, 1, 2 (specialised: 3 compiled in); specular power 10; REFLECTIVITY 0.35",
        "lights: none (ambient only); specular power 10; REFRACTION_INDEX 1.5",
        "lights: 0, 1, 2 (specialised: 3 compiled in); specular power 48\n", "cube texture 0: six files, faces 256x256"})
    EXPECT_NE(r.output.find(line), std::string::npos) << "missing: " << line << "\n" << r.output;
  EXPECT_FALSE(r.has("listed by no object")) << "the default scene uses all it loads\n" << r.output;
}

// Past 16 lights an object is drawn on the clustered path, and a run of IDs is written short.
TEST(CheckSummary, SaysHowEachObjectsLightsReachIt) {
  const std::filesystem::path sm =
      std::filesystem::path(PHONG_SOURCE_DIR) / "scenes" / "lights" / "SM.txt";
  const auto r = runCommand(shellQuote(PHONG_BINARY) + " check " + shellQuote(sm.string()));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(r.has("lights: 0-1200 (clustered: 1200 looked up per pixel, 1 compiled in); "
                    "specular power 24\n"))
      << r.output.substr(0, 2000);
}

// The resources that no object names are listed once, by ID: often a wrong ID in SM.txt.
TEST(CheckSummary, ListsResourcesNoObjectNames) {
  phong::test::TempDir dir;
  writeScene(dir, "");
  writeFile(dir / "RM.txt",
            "#Models: 2\nID 0\nFILE m.nfg\nID 7\nFILE spare.nfg\n#2D Textures: 1\nID 3 wall\n"
            "FILE t.tga\n#Shaders: 1\nID 0\nVS s.vs\nFS s.fs\n");
  std::filesystem::copy_file(dir / "m.nfg", dir / "spare.nfg");
  phong::test::writeImage(dir / "t.tga", phong::Image{1, 1, 3, {255, 255, 255}});
  const auto r = runCommand(check(dir) + " --no-compile");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(r.has("  listed by no object: model 7 (spare.nfg), texture 3 \"wall\" (t.tga)\n"))
      << r.output;
}

// A shadowed light says its map's size and softness; an object says which shadows it opts out of,
// and says nothing where it keeps the defaults.
TEST(CheckSummary, SaysWhichLightsCastShadowsAndWhichObjectsOptOut) {
  phong::test::TempDir dir;
  writeScene(dir, "");
  writeFile(dir / "SM.txt",
            "#Objects: 3\nID 0\nMODEL 0\nSHADER 0\nNUM_LIGHTS 3\nLIGHT 0\nLIGHT 1\nLIGHT 2\n"
            "CAST_SHADOW 0\nPOSITION 1, 2, 3\n"
            "ID 1\nMODEL 0\nSHADER 0\nRECEIVE_SHADOW off\nPOSITION 4, 5, 6\n"
            "ID 2\nMODEL 0\nSHADER 0\nCAST_SHADOW 1\nRECEIVE_SHADOW ON\nPOSITION 7, 8, 9\n"
            "#LIGHTS\nID 0\nTYPE DIRECTIONAL\nPOS/DIR 0, -1, 0\nCOLOR 1, 1, 1\nSHADOW ON\n"
            "ID 1\nTYPE POINT\nPOS/DIR 0, 3, 0\nCOLOR 1, 1, 1\nshadow 1\nSHADOW_SIZE 512\n"
            "SHADOW_SOFTNESS 2.5\n"
            "ID 2\nTYPE POINT\nPOS/DIR 0, 4, 0\nCOLOR 1, 1, 1\nSHADOW OFF\nSHADOW_SIZE 256\n");
  const auto r = runCommand(check(dir) + " --no-compile");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(r.has("position (1, 2, 3), rotation (0, 0, 0) rad, scale (1, 1, 1), casts no "
                    "shadow\n"))
      << r.output;
  EXPECT_TRUE(r.has("position (4, 5, 6), rotation (0, 0, 0) rad, scale (1, 1, 1), receives no "
                    "shadow\n"))
      << r.output;
  EXPECT_TRUE(r.has("position (7, 8, 9), rotation (0, 0, 0) rad, scale (1, 1, 1)\n")) << r.output;
  EXPECT_TRUE(r.has("light 0: DIRECTIONAL direction (0, -1, 0), colour (1, 1, 1), shadow (size "
                    "default, softness 1)\n"))
      << r.output;
  EXPECT_TRUE(r.has("light 1: POINT at (0, 3, 0), colour (1, 1, 1), shadow (size 512, softness "
                    "2.5)\n"))
      << r.output;
  EXPECT_TRUE(r.has("light 2: POINT at (0, 4, 0), colour (1, 1, 1)\n")) << r.output;
}

// --angles says how to read ROTATION: auto (radians here: no angle exceeds 2 pi), deg, rad.
TEST(CheckCommand, AnglesOptionPicksTheUnitOfRotations) {
  phong::test::TempDir dir;
  writeScene(dir, "ROTATION 0, 1.5, 0\n");
  auto checkWith = [&](const std::string& args) { return runCommand(check(dir) + " " + args); };
  EXPECT_TRUE(checkWith("").has("rotation (0, 1.5, 0) rad"));
  EXPECT_TRUE(checkWith("--angles rad").has("rotation (0, 1.5, 0) rad"));
  EXPECT_TRUE(checkWith("--angles deg").has("rotation (0, 0.0261799, 0) rad"));
  EXPECT_TRUE(checkWith("--angles DEG").has("rotation (0, 0.0261799, 0) rad"));
  const auto bad = checkWith("--angles 1");
  EXPECT_EQ(bad.exitCode, 1) << bad.output;
  EXPECT_TRUE(bad.has("--angles: expected auto, deg or rad, found '1'")) << bad.output;
}

// check compiles the shaders on a headless context, as render would: a syntax error is found
// without drawing anything. --no-compile checks the files alone.
TEST(CheckCommand, CompilesTheShaders) {
  phong::test::TempDir dir;
  writeScene(dir, "", "precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0) +; }\n");
  const std::string command = check(dir);
  const auto compiled = runCommand(command);
  EXPECT_EQ(compiled.exitCode, 2) << compiled.output;
  EXPECT_TRUE(compiled.lineHas({"s.fs:2:", "error"})) << compiled.output;
  EXPECT_TRUE(compiled.has("phong check: the scene is not valid")) << compiled.output;

  const auto filesOnly = runCommand(command + " --no-compile");
  EXPECT_EQ(filesOnly.exitCode, 0) << filesOnly.output;
  EXPECT_TRUE(filesOnly.has("shaders: not compiled (--no-compile)")) << filesOnly.output;

  writeFile(dir / "s.fs", "precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n");
  const auto fixed = runCommand(command);
  EXPECT_EQ(fixed.exitCode, 0) << fixed.output;
  EXPECT_TRUE(fixed.has("shaders: compiled and linked with OpenGL ES")) << fixed.output;
}

// A course shader with names the engine has never seen: the table says how each was bound, and a
// UNIFORM line of the shader record settles the one the words cannot.
TEST(CheckBindings, TheTableSaysHowEachInputWasBound) {
  phong::test::TempDir dir;
  writeScene(dir, "");
  writeFile(dir / "s.vs",
            "attribute vec3 inPosition;\nuniform mat4 u_mvpMatrix;\nuniform mat4 u_matT;\n"
            "void main() { gl_Position = u_matT * u_mvpMatrix * vec4(inPosition, 1.0); }\n");
  writeFile(dir / "s.fs",
            "precision mediump float;\nuniform sampler2D u_Texture1;\nuniform float u_glow;\n"
            "void main() { gl_FragColor = texture2D(u_Texture1, vec2(0.5)) * u_glow; }\n");
  auto r = runCommand(check(dir));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* row :
       {"shader 0 (s.vs + s.fs) binds:\n",
        "  attribute  inPosition   vec3       POSITION               by words\n",
        "  uniform    u_mvpMatrix  mat4       WORLD_VIEW_PROJECTION  by words\n",
        "  uniform    u_Texture1   sampler2D  TEXTURE 0              by words (numbered from 1)\n",
        "  uniform    u_matT       mat4       unset                  unset\n",
        "s.vs:3:14: warning: uniform 'u_matT' is left unset: its words name nothing the engine "
        "sets (if it is one the engine has, say which in shader 0's record of RM.txt: UNIFORM "
        "u_matT <MEANING>",
        "s.fs:3:15: warning: uniform 'u_glow' is left unset"})
    EXPECT_TRUE(r.has(row)) << "missing: " << row << "\n" << r.output;

  writeFile(dir / "RM.txt",
            "#Models\nID 0\nFILE m.nfg\n#Shaders\nID 0\nVS s.vs\nFS s.fs\n"
            "UNIFORM u_matT VIEW\nUNIFORM u_glow NONE\nUNIFORM u_gone TIME\n");
  r = runCommand(check(dir));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(r.has("  uniform    u_matT       mat4       VIEW                   explicit\n"))
      << r.output;
  EXPECT_FALSE(r.has("'u_matT' is left unset")) << r.output;
  EXPECT_FALSE(r.has("'u_glow' is left unset")) << r.output;
  EXPECT_TRUE(
      r.has("RM.txt:10:9: warning: uniform 'u_gone' is not an active input of s.vs + "
            "s.fs (misspelt, or unused so the compiler removed it)"))
      << r.output;
}

TEST(CheckBindings, AnUnknownMeaningIsAnErrorAtItsPlace) {
  phong::test::TempDir dir;
  writeScene(dir, "");
  writeFile(dir / "RM.txt",
            "#Models\nID 0\nFILE m.nfg\n#Shaders\nID 0\nVS s.vs\nFS s.fs\n"
            "UNIFORM u_x SHININESS\nATTRIBUTE a_q WORLD\n");
  const auto r = runCommand(check(dir) + " --no-compile");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_TRUE(
      r.has("RM.txt:8:13: error: unknown uniform meaning 'SHININESS' for 'u_x': expected "
            "WORLD_VIEW_PROJECTION, WORLD, VIEW"))
      << r.output;
  EXPECT_TRUE(
      r.has("RM.txt:9:15: error: unknown attribute meaning 'WORLD' for 'a_q': expected "
            "POSITION, UV, NORMAL, BINORMAL, TANGENT, NONE"))
      << r.output;
}

// A frame with nothing in it says so, and why per object: here the matrix its shader leaves unset.
TEST(RenderWarnings, NoPixelAtAllIsAWarningNamingTheUnsetInputs) {
  phong::test::TempDir dir;
  writeScene(dir, "");
  phong::NfgMesh mesh;
  mesh.vertices.resize(3);
  mesh.vertices[0].pos = {-1.0f, -1.0f, 0.0f};
  mesh.vertices[1].pos = {1.0f, -1.0f, 0.0f};
  mesh.vertices[2].pos = {0.0f, 1.0f, 0.0f};
  mesh.indices = {0, 1, 2};
  writeFile(dir / "m.nfg", phong::writeNfg(mesh));
  const std::string png = shellQuote((dir / "a.png").string());
  const std::string render =
      shellQuote(PHONG_BINARY) + " render " + shellQuote((dir / "SM.txt").string()) + " -o " + png;
  auto r = runCommand(render);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_FALSE(r.has("no object shows")) << r.output;

  writeFile(dir / "s.vs",
            "attribute vec3 a_posL;\nuniform mat4 u_matT;\n"
            "void main() { gl_Position = u_matT * vec4(a_posL, 1.0); }\n");
  r = runCommand(render);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(r.has("phong render: warning: no object shows a single pixel at t = 0.00"))
      << r.output;
  EXPECT_TRUE(r.has("object 0 (model 0 m.nfg, shader 0 s.vs + s.fs): 0 pixels: ")) << r.output;
  EXPECT_TRUE(r.has("; its shader leaves u_matT (mat4) unset (see phong check)")) << r.output;
  r = runCommand(render + " --stats");
  EXPECT_TRUE(r.has("its shader leaves u_matT (mat4) unset")) << r.output;
}

}  // namespace
