// A Scene: RM.txt and SM.txt resolved into meshes, images, shader sources, objects and lights.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "formats/diagnostics.h"
#include "formats/nfg.h"
#include "formats/rm.h"
#include "formats/sm.h"
#include "formats/sm_edit.h"
#include "formats/tga.h"
#include "scene/post_effects.h"
#include "scene/shader_binding.h"
#include "scene/shader_source.h"

namespace phong {

enum class AngleUnit { Auto, Degrees, Radians };

struct LoadOptions {
  std::filesystem::path sm;
  std::filesystem::path rm;                  // empty: RM.txt beside the SM.txt
  std::vector<std::filesystem::path> bases;  // --base, searched first
  AngleUnit angles = AngleUnit::Auto;
  std::filesystem::path engineShaders;       // the engine's shaders/ folder; searched last
  std::vector<SmEdit> edits;                 // --set: made to the SM.txt's text as it is read
  std::filesystem::path em;                  // --em; empty: an EM.txt beside the RM.txt, if any
  std::string effect;                        // --effect: what the frame is drawn through
  // The effects will be drawn (--em, --effect, phong check): their problems are errors.
  bool effectsNeeded = false;
};

struct HeightMap {
  std::string path;
  int size = 0;  // size x size heights
  std::vector<uint8_t> heights;
};

struct Model {
  RecordHead head;
  std::string path;
  NfgMesh mesh;
  std::optional<HeightMap> heightMap;  // TERRAIN_FILE's height map
  std::vector<std::string> besideFiles{};  // files read beside the model (glTF buffers)
};

struct Texture {
  RecordHead head;
  std::string path;
  Image image;
  Sampler sampler;
};

// Faces in GL order: +X, -X, +Y, -Y, +Z, -Z.
struct CubeTexture {
  RecordHead head;
  CubeLayout layout = CubeLayout::Single;
  bool folder = false;             // a Single FILE that named a folder (or prefix) of faces
  std::vector<std::string> paths;  // the files read
  std::array<Image, 6> faces;
  Sampler sampler;
};

struct Shader {
  RecordHead head;
  std::string vsPath, fsPath;
  std::string vsSource, fsSource;  // with #include lines replaced by the files they name
  SourceMap vsMap, fsMap;          // where the lines of vsSource and fsSource were written
  RenderStates states;
  std::vector<ExplicitBinding> bindings;  // UNIFORM / ATTRIBUTE lines of its record
  std::string rmPath, rmText;             // where those lines are (set only when there are some)
  ShaderKind kind = ShaderKind::Scene;    // an RM.txt shader, or an EM.txt effect shader
};

struct Light {
  int id = 0;
  std::string label;
  LightType type = LightType::Point;
  glm::vec3 posDir{0.0f};
  glm::vec3 color{1.0f};
  glm::vec3 specularColor{1.0f};
  Motion motion = Motion::None;
  float radius = 0.0f;
  float speed = 0.0f;  // degrees per second
  glm::vec3 spotDirection{0.0f, -1.0f, 0.0f};
  float spotInner = 20.0f, spotOuter = 30.0f;  // degrees
  float range = 0.0f;                          // 0: infinite
  bool shadow = false;                         // SHADOW ON: it casts shadows
  int shadowSize = 0;                          // the map's texels; 0: the default for its type
  float shadowSoftness = 1.0f;                 // the filter's radius in texels
};

// A light as it stands at one moment.
struct LightState {
  LightType type = LightType::Point;
  glm::vec3 position{0.0f};   // POINT, SPOT
  glm::vec3 direction{0.0f};  // DIRECTIONAL: unit vector the light travels along
  glm::vec3 color{1.0f};
  glm::vec3 specularColor{1.0f};
  glm::vec3 spotDirection{0.0f, -1.0f, 0.0f};  // unit
  float cosInner = 1.0f, cosOuter = 1.0f;
  float range = 0.0f;
};

// MOVING CIRCLE: pos(t) = centre + RADIUS * (cos a, 0, sin a), a = radians(SPEED * t).
LightState lightAt(const Light& light, double seconds);

struct Fog {
  glm::vec3 color{1.0f};
  float start = 0.0f;
  float range = 1.0f;
};

struct Object {
  RecordHead head;
  std::string type;
  int model = -1;                 // index into Scene::models
  std::vector<int> textures;      // indices into Scene::textures, in texture-unit order
  std::vector<int> cubeTextures;  // indices into Scene::cubeTextures
  int shader = -1;                // index into Scene::shaders
  std::vector<int> lights;        // indices into Scene::lights
  int heightMap = -1;             // index into Scene::heightMaps
  // The specific parameters as written; those the renderer reads are also resolved at load into
  // the fields below, whose initial values are the defaults.
  std::map<std::string, float> parameters;
  float specularPower = 10.0f;    // SPECULAR_POWER
  float reflectivity = 0.5f;      // REFLECTIVITY (paint)
  float refractionIndex = 1.33f;  // REFRACTION_INDEX (glass)
  float fireDmax = 0.1f;          // FIRE_DMAX (fire)
  std::optional<float> ambientWeight;  // the object's own AMBIENT_WEIGHT; else the scene's
  glm::vec3 position{0.0f};
  glm::vec3 rotation{0.0f};  // radians
  glm::vec3 scale{1.0f};
  float tiling = 1.0f;
  bool visible = true;
  bool castShadow = true, receiveShadow = true;  // CAST_SHADOW, RECEIVE_SHADOW
  std::optional<Fog> fog;

  // T * Ry * Rx * Rz * S
  glm::mat4 world() const;
};

struct Camera {
  glm::vec3 position{0.0f, 1.0f, 5.0f};
  glm::vec3 target{0.0f, 1.0f, 0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float nearPlane = 0.1f, farPlane = 500.0f;
  float fovY = 0.785398f;  // radians
  std::optional<float> aspect;
  float speed = 5.0f, rotationSpeed = 1.0f;
};

struct Scene {
  std::filesystem::path smPath, rmPath;
  std::vector<Model> models;
  std::vector<Texture> textures;
  std::vector<CubeTexture> cubeTextures;
  std::vector<Shader> shaders;
  std::vector<HeightMap> heightMaps;
  std::vector<Object> objects;
  std::vector<Light> lights;
  glm::vec3 ambientColor{0.0f};
  float ambientWeight = 0.0f;
  Camera camera;
  std::optional<Fog> fog;
  bool anglesInDegrees = false;
  std::filesystem::path emPath;       // the EM.txt read; empty: none
  std::vector<Shader> effectShaders;  // the EM.txt's, then the engine's
  std::vector<PostEffect> effects;    // the EM.txt's in file order, then the engine's
  bool effectsNeeded = false;         // LoadOptions::effectsNeeded or an --em
};

// Loads and validates everything. Returns nothing when there are errors (all in `out`).
std::optional<Scene> loadScene(const LoadOptions& options, Diagnostics& out);

// Every shader of `scene` made the engine's unlit.vs / unlit.fs, read from `engineShaders`: the
// baseline a lit scene's cost is measured against. False, with `why`, when they cannot be read.
bool drawUnlit(Scene& scene, const std::filesystem::path& engineShaders, std::string& why);

}  // namespace phong
