// SM.txt: the scene (objects, lights, camera, fog).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "formats/diagnostics.h"
#include "formats/record.h"
#include "formats/rm.h"

namespace phong {

struct FogDesc {
  glm::vec4 color{1.0f};
  float start = 0.0f;
  float range = 1.0f;
  Place place;
};

struct ObjectDesc {
  RecordHead head;
  std::optional<IdRef> model;
  std::vector<IdRef> textures;
  std::vector<IdRef> cubeTextures;
  // CUBETEXTURES n without CUBETEX lines: the cube is implied (where the RM has only one).
  std::optional<Place> impliedCube;
  std::optional<IdRef> shader;
  std::vector<IdRef> lights;
  std::map<std::string, float> parameters;  // NUM_SPECIFIC_PARAMETER lines, by upper-case name
  glm::vec3 position{0.0f};
  glm::vec3 rotation{0.0f};  // as written: radians, or degrees (see --angles)
  Place rotationPlace;
  glm::vec3 scale{1.0f};
  float tiling = 1.0f;
  std::optional<IdRef> heightMap;
  bool visible = true;
  std::string type;  // TYPE word: a label
  std::optional<FogDesc> fog;
  // AMBIENT_WEIGHT in the object's record: its own share of the ambient colour, in place of the
  // scene's AMBIENTWEIGHT.
  std::optional<float> ambientWeight;
  bool castShadow = true, receiveShadow = true;  // CAST_SHADOW, RECEIVE_SHADOW

  float specularPower() const {
    auto it = parameters.find("SPECULAR_POWER");
    return it == parameters.end() ? 10.0f : it->second;
  }
};

enum class LightType { Directional, Point, Spot };
enum class Motion { None, Circle };
const char* lightTypeName(LightType t);

struct LightDesc {
  RecordHead head;
  LightType type = LightType::Point;
  glm::vec3 posDir{0.0f};  // DIRECTIONAL: the direction light travels; else the position
  glm::vec4 color{1.0f};
  std::optional<glm::vec3> specularColor;  // default: color
  Motion motion = Motion::None;
  float radius = 0.0f;
  float speed = 0.0f;  // degrees per second
  glm::vec3 spotDirection{0.0f, -1.0f, 0.0f};
  float spotInner = 20.0f;  // degrees
  float spotOuter = 30.0f;
  std::optional<float> range;
  std::optional<int> object;
  bool shadow = false;
  int shadowSize = 0;           // texels; 0: the engine's default for the light's type
  float shadowSoftness = 1.0f;  // the filter's radius in texels
};

struct CameraDesc {
  glm::vec3 position{0.0f, 1.0f, 5.0f};
  glm::vec3 target{0.0f, 1.0f, 0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float nearPlane = 0.1f;
  float farPlane = 500.0f;
  float fovY = 0.785398f;  // radians
  std::optional<float> aspect;
  float speed = 5.0f;
  float rotationSpeed = 1.0f;
  Place place;
  // Where each was given (line 0: not given), for messages about the pose and the planes.
  Place positionPlace, targetPlace, upPlace, nearPlace, farPlace;
};

struct SmFile {
  std::vector<ObjectDesc> objects;
  std::vector<LightDesc> lights;
  glm::vec3 ambientColor{0.0f};
  float ambientWeight = 0.0f;
  std::vector<CameraDesc> cameras;  // the first is active; none: the default camera
  std::optional<FogDesc> fog;
};

SmFile parseSm(std::string_view text, std::string_view file, Diagnostics& out);

}  // namespace phong
