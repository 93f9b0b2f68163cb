#include "formats/sm_fields.h"

#include "formats/text.h"

namespace phong {
namespace {

using Words = const char* const[];

constexpr Words kModel = {"MODEL"}, kShader = {"SHADER"}, kHeightMap = {"HEIGHTMAP", "HEIGHT_MAP"},
                kPosition = {"POSITION"}, kRotation = {"ROTATION"}, kScale = {"SCALE"},
                kTiling = {"TILING_FACTOR", "TILING"}, kVisible = {"VISIBLE"},
                kAmbientWeight = {"AMBIENT_WEIGHT"}, kLabel = {"TYPE"},
                kSpecularPower = {"SPECULAR_POWER", "SPEC_POWER"}, kReflectivity = {"REFLECTIVITY"},
                kRefraction = {"REFRACTION_INDEX"}, kFireDmax = {"FIRE_DMAX"},
                kHeightScale = {"HEIGHT_SCALE"}, kFogColor = {"FOG_COLOR"},
                kFogStart = {"FOG_START"}, kFogRange = {"FOG_RANGE", "FOG_LENGTH"};

constexpr SmField kObject[] = {
    {"MODEL", kModel, SmValue::Integer, 1, 1, "a model ID"},
    {"SHADER", kShader, SmValue::Integer, 1, 1, "a shader ID"},
    {"HEIGHTMAP", kHeightMap, SmValue::Integer, 1, 1, "a texture ID"},
    {"POSITION", kPosition, SmValue::Numbers, 3, 3, "x, y, z"},
    {"ROTATION", kRotation, SmValue::Numbers, 3, 3, "x, y, z angles"},
    {"SCALE", kScale, SmValue::Numbers, 3, 3, "x, y, z"},
    {"TILING_FACTOR", kTiling, SmValue::Numbers, 1, 1, "a tiling factor"},
    {"VISIBLE", kVisible, SmValue::Integer, 1, 1, "0 or 1"},
    {"AMBIENT_WEIGHT", kAmbientWeight, SmValue::Numbers, 1, 1, "a weight"},
    {"TYPE", kLabel, SmValue::Text, 1, 1, "a label"},
    {"SPECULAR_POWER", kSpecularPower, SmValue::Numbers, 1, 1, "a shininess exponent", true},
    {"REFLECTIVITY", kReflectivity, SmValue::Numbers, 1, 1, "a number", true},
    {"REFRACTION_INDEX", kRefraction, SmValue::Numbers, 1, 1, "a number", true},
    {"FIRE_DMAX", kFireDmax, SmValue::Numbers, 1, 1, "a number", true},
    {"HEIGHT_SCALE", kHeightScale, SmValue::Numbers, 1, 1, "a number", true},
    {"FOG_COLOR", kFogColor, SmValue::Numbers, 3, 4, "r, g, b[, a]"},
    {"FOG_START", kFogStart, SmValue::Numbers, 1, 1, "a distance"},
    {"FOG_RANGE", kFogRange, SmValue::Numbers, 1, 1, "a distance"},
};

constexpr Words kPosDir = {"POS/DIR", "POS_DIR", "POSDIR", "POSITION", "DIRECTION", "POS", "DIR"},
                kType = {"TYPE"}, kColor = {"COLOR", "COLOUR", "DIFFUSE_COLOR"},
                kSpecular = {"SPECULAR_COLOR", "SPECULAR_COLOUR"},
                kMoving = {"MOVING", "MOVE", "MOTION"}, kRadius = {"RADIUS"}, kSpeed = {"SPEED"},
                kSpotDirection = {"SPOT_DIRECTION"}, kSpotAngle = {"SPOT_ANGLE"},
                kRange = {"RANGE"}, kObjectId = {"OBJECT"};

constexpr SmField kLight[] = {
    {"POS/DIR", kPosDir, SmValue::Numbers, 3, 3, "x, y, z"},
    {"TYPE", kType, SmValue::LightType, 1, 1, "DIRECTIONAL, POINT or SPOT"},
    {"COLOR", kColor, SmValue::Numbers, 3, 4, "r, g, b[, a]"},
    {"SPECULAR_COLOR", kSpecular, SmValue::Numbers, 3, 4, "r, g, b[, a]"},
    {"MOVING", kMoving, SmValue::Motion, 1, 1, "NONE or CIRCLE"},
    {"RADIUS", kRadius, SmValue::Numbers, 1, 1, "a radius"},
    {"SPEED", kSpeed, SmValue::Numbers, 1, 1, "a speed in degrees per second"},
    {"SPOT_DIRECTION", kSpotDirection, SmValue::Numbers, 3, 3, "x, y, z"},
    {"SPOT_ANGLE", kSpotAngle, SmValue::Numbers, 2, 2, "inner, outer angles in degrees"},
    {"RANGE", kRange, SmValue::Numbers, 1, 1, "a distance"},
    {"OBJECT", kObjectId, SmValue::Integer, 1, 1, "an object ID"},
};

constexpr Words kCameraPosition = {"POSITION", "POS"}, kTarget = {"TARGET"}, kUp = {"UP"},
                kNear = {"NEAR"}, kFar = {"FAR"}, kFov = {"FOV", "FOVY"}, kAspect = {"ASPECT"},
                kMoveSpeed = {"SPEED", "MOVE_SPEED", "MOVING_SPEED"},
                kTurnSpeed = {"SPEED_ROT", "ROTATE_SPEED", "ROTATION_SPEED", "ROTATING_SPEED"};

constexpr SmField kCamera[] = {
    {"POSITION", kCameraPosition, SmValue::Numbers, 3, 3, "x, y, z"},
    {"TARGET", kTarget, SmValue::Numbers, 3, 3, "x, y, z"},
    {"UP", kUp, SmValue::Numbers, 3, 3, "x, y, z"},
    {"NEAR", kNear, SmValue::Numbers, 1, 1, "a distance"},
    {"FAR", kFar, SmValue::Numbers, 1, 1, "a distance"},
    {"FOV", kFov, SmValue::Numbers, 1, 1, "an angle"},
    {"ASPECT", kAspect, SmValue::Numbers, 1, 1, "a width / height ratio"},
    {"SPEED", kMoveSpeed, SmValue::Numbers, 1, 1, "a speed"},
    {"SPEED_ROT", kTurnSpeed, SmValue::Numbers, 1, 1, "a turning speed"},
};

// In #LIGHTS, beside the lights' own COLOR lines.
constexpr Words kAmbientColor = {"AMBIENTCOLOR", "AMBIENT_COLOR", "AMBIENTCOLOUR"},
                kAmbientWeightLine = {"AMBIENTWEIGHT", "AMBIENT_WEIGHT"};

constexpr SmField kAmbient[] = {
    {"COLOR", kAmbientColor, SmValue::Numbers, 3, 4, "r, g, b[, a]", false, "AmbientColor"},
    {"WEIGHT", kAmbientWeightLine, SmValue::Numbers, 1, 1, "a weight", false, "AmbientWeight"},
};

constexpr Words kFogColorLine = {"FOG_COLOR", "COLOR", "COLOUR"},
                kFogStartLine = {"FOG_START", "START"},
                kFogRangeLine = {"FOG_RANGE", "RANGE", "FOG_LENGTH", "LENGTH"};

constexpr SmField kFog[] = {
    {"COLOR", kFogColorLine, SmValue::Numbers, 3, 4, "r, g, b[, a]"},
    {"START", kFogStartLine, SmValue::Numbers, 1, 1, "a distance"},
    {"RANGE", kFogRangeLine, SmValue::Numbers, 1, 1, "a distance"},
};

}  // namespace

const char* smRecordName(SmRecord r) {
  switch (r) {
    case SmRecord::Object:
      return "object";
    case SmRecord::Light:
      return "light";
    case SmRecord::Camera:
      return "camera";
    case SmRecord::Ambient:
      return "ambient";
    case SmRecord::Fog:
      return "fog";
  }
  return "?";
}

std::span<const SmSectionInfo> smSections() {
  static constexpr SmSectionInfo kSections[] = {
      {"OBJECTS", SmSection::Objects, Purpose::General},
      {"OBJECT", SmSection::Objects, Purpose::General},
      {"TERRAIN", SmSection::Objects, Purpose::Terrain},
      {"TERRAINS", SmSection::Objects, Purpose::Terrain},
      {"SKYBOX", SmSection::Objects, Purpose::Skybox},
      {"FIRE", SmSection::Objects, Purpose::Fire},
      {"LIGHTS", SmSection::Lights, Purpose::General},
      {"LIGHT", SmSection::Lights, Purpose::General},
      {"CAMERA", SmSection::Camera, Purpose::General},
      {"CAMERAS", SmSection::Camera, Purpose::General},
      {"FOG", SmSection::Fog, Purpose::General},
  };
  return kSections;
}

SmSection smSectionOf(std::string_view name, Purpose* purpose) {
  for (const SmSectionInfo& s : smSections())
    if (name == s.name) {
      if (purpose) *purpose = s.purpose;
      return s.section;
    }
  if (purpose) *purpose = Purpose::General;
  return SmSection::None;
}

std::span<const SmField> smFields(SmRecord record) {
  switch (record) {
    case SmRecord::Object:
      return kObject;
    case SmRecord::Light:
      return kLight;
    case SmRecord::Camera:
      return kCamera;
    case SmRecord::Ambient:
      return kAmbient;
    case SmRecord::Fog:
      return kFog;
  }
  return {};
}

const SmField* findSmField(SmRecord record, std::string_view keyword, bool asKey) {
  for (const SmField& f : smFields(record)) {
    if (asKey && iequals(keyword, f.name)) return &f;
    for (const char* k : f.keywords)
      if (iequals(keyword, k)) return &f;
  }
  return nullptr;
}

}  // namespace phong
