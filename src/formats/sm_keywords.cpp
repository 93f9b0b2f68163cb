#include "formats/sm_keywords.h"

namespace phong {
namespace {

using enum SmUse;
using K = SmKey;
using V = SmValue;

// Each record's keywords: its fields first (what the writer edits, in the order messages list
// them), then its counts and lists. A new keyword is a line here and its case in the reader.
// One line per keyword (two where it is long), out of clang-format's way:
// clang-format off
constexpr SmField kObject[] = {
    {K::Model, "MODEL", {"MODEL"}, FieldOnce, V::Integer, 1, 1, "a model ID"},
    {K::Shader, "SHADER", {"SHADER"}, FieldOnce, V::Integer, 1, 1, "a shader ID"},
    {K::HeightMap, "HEIGHTMAP", {"HEIGHTMAP", "HEIGHT_MAP"}, FieldOnce, V::Integer, 1, 1,
     "a texture ID"},
    {K::Position, "POSITION", {"POSITION"}, FieldOnce, V::Numbers, 3, 3, "x, y, z"},
    {K::Rotation, "ROTATION", {"ROTATION"}, FieldOnce, V::Numbers, 3, 3, "x, y, z angles"},
    {K::Scale, "SCALE", {"SCALE"}, FieldOnce, V::Numbers, 3, 3, "x, y, z"},
    {K::Tiling, "TILING_FACTOR", {"TILING_FACTOR", "TILING"}, FieldOnce, V::Numbers, 1, 1,
     "a tiling factor"},
    {K::Visible, "VISIBLE", {"VISIBLE"}, FieldOnce, V::Integer, 1, 1, "0 or 1"},
    {K::AmbientWeight, "AMBIENT_WEIGHT", {"AMBIENT_WEIGHT"}, FieldOnce, V::Numbers, 1, 1,
     "a weight"},
    {K::CastShadow, "CAST_SHADOW", {"CAST_SHADOW"}, FieldOnce, V::Switch, 1, 1, "0 or 1"},
    {K::ReceiveShadow, "RECEIVE_SHADOW", {"RECEIVE_SHADOW"}, FieldOnce, V::Switch, 1, 1, "0 or 1"},
    {K::Label, "TYPE", {"TYPE"}, FieldOnce, V::Text, 1, 1, "a label"},
    {K::SpecularPower, "SPECULAR_POWER", {"SPECULAR_POWER", "SPEC_POWER"}, FieldOnce, V::Numbers,
     1, 1, "a shininess exponent", true},
    {K::Reflectivity, "REFLECTIVITY", {"REFLECTIVITY"}, FieldOnce, V::Numbers, 1, 1, "a number",
     true},
    {K::RefractionIndex, "REFRACTION_INDEX", {"REFRACTION_INDEX"}, FieldOnce, V::Numbers, 1, 1,
     "a number", true},
    {K::FireDmax, "FIRE_DMAX", {"FIRE_DMAX"}, FieldOnce, V::Numbers, 1, 1, "a number", true},
    {K::HeightScale, "HEIGHT_SCALE", {"HEIGHT_SCALE"}, FieldOnce, V::Numbers, 1, 1, "a number",
     true},
    {K::FogColor, "FOG_COLOR", {"FOG_COLOR"}, Field, V::Numbers, 3, 4, "r, g, b[, a]"},
    {K::FogStart, "FOG_START", {"FOG_START"}, Field, V::Numbers, 1, 1, "a distance"},
    {K::FogRange, "FOG_RANGE", {"FOG_RANGE", "FOG_LENGTH"}, Field, V::Numbers, 1, 1, "a distance"},
    {K::TextureCount, "NUM_TEXTURES", {"NUM_TEXTURES", "TEXTURES"}, CountOnce},
    {K::Texture, "TEXTURE", {"TEXTURE"}, List},
    {K::CubeCount, "NUM_CUBE_TEXTURES", {"NUM_CUBE_TEXTURES", "CUBETEXTURES", "NUM_CUBETEXTURES"},
     CountOnce},
    {K::Cube, "CUBETEX", {"CUBETEX", "CUBE_TEXTURE", "CUBETEXTURE"}, List},
    {K::LightCount, "NUM_LIGHTS", {"NUM_LIGHTS", "LIGHTS"}, CountOnce},
    {K::Light, "LIGHT", {"LIGHT"}, List},
    {K::ParameterCount, "NUM_SPECIFIC_PARAMETER",
     {"NUM_SPECIFIC_PARAMETER", "NUM_SPECIFIC_PARAMETERS"}, CountOnce},
};

constexpr SmField kLight[] = {
    {K::PosDir, "POS/DIR", {"POS/DIR", "POS_DIR", "POSDIR", "POSITION", "DIRECTION", "POS", "DIR"},
     FieldOnce, V::Numbers, 3, 3, "x, y, z"},
    {K::LightType, "TYPE", {"TYPE"}, FieldOnce, V::LightType, 1, 1, "DIRECTIONAL, POINT or SPOT"},
    {K::Color, "COLOR", {"COLOR", "COLOUR", "DIFFUSE_COLOR"}, FieldOnce, V::Numbers, 3, 4,
     "r, g, b[, a]"},
    {K::SpecularColor, "SPECULAR_COLOR", {"SPECULAR_COLOR", "SPECULAR_COLOUR"}, FieldOnce,
     V::Numbers, 3, 4, "r, g, b[, a]"},
    {K::Motion, "MOVING", {"MOVING", "MOVE", "MOTION"}, FieldOnce, V::Motion, 1, 1,
     "NONE or CIRCLE"},
    {K::Radius, "RADIUS", {"RADIUS"}, FieldOnce, V::Numbers, 1, 1, "a radius"},
    {K::Speed, "SPEED", {"SPEED"}, FieldOnce, V::Numbers, 1, 1, "a speed in degrees per second"},
    {K::SpotDirection, "SPOT_DIRECTION", {"SPOT_DIRECTION"}, FieldOnce, V::Numbers, 3, 3,
     "x, y, z"},
    {K::SpotAngle, "SPOT_ANGLE", {"SPOT_ANGLE"}, FieldOnce, V::Numbers, 2, 2,
     "inner, outer angles in degrees"},
    {K::Range, "RANGE", {"RANGE"}, FieldOnce, V::Numbers, 1, 1, "a distance"},
    {K::Shadow, "SHADOW", {"SHADOW"}, FieldOnce, V::Switch, 1, 1, "ON or OFF"},
    {K::ShadowSize, "SHADOW_SIZE", {"SHADOW_SIZE"}, FieldOnce, V::Integer, 1, 1,
     "a power of two from 64 to 4096"},
    {K::ShadowSoftness, "SHADOW_SOFTNESS", {"SHADOW_SOFTNESS"}, FieldOnce, V::Numbers, 1, 1,
     "a radius in texels from 0 to 8"},
    {K::Object, "OBJECT", {"OBJECT"}, FieldOnce, V::Integer, 1, 1, "an object ID"},
    {K::LightsCount, "LIGHTSCOUNT", {"LIGHTSCOUNT", "LIGHTS_COUNT", "NUM_LIGHTS", "LIGHTCOUNT"},
     Count},
};

constexpr SmField kCamera[] = {
    {K::Position, "POSITION", {"POSITION", "POS"}, Field, V::Numbers, 3, 3, "x, y, z"},
    {K::Target, "TARGET", {"TARGET"}, Field, V::Numbers, 3, 3, "x, y, z"},
    {K::Up, "UP", {"UP"}, Field, V::Numbers, 3, 3, "x, y, z"},
    {K::Near, "NEAR", {"NEAR"}, Field, V::Numbers, 1, 1, "a distance"},
    {K::Far, "FAR", {"FAR"}, Field, V::Numbers, 1, 1, "a distance"},
    {K::Fov, "FOV", {"FOV", "FOVY"}, Field, V::Numbers, 1, 1, "an angle"},
    {K::Aspect, "ASPECT", {"ASPECT"}, Field, V::Numbers, 1, 1, "a width / height ratio"},
    {K::Speed, "SPEED", {"SPEED", "MOVE_SPEED", "MOVING_SPEED", "MOVING SPEED"}, Field, V::Numbers,
     1, 1, "a speed"},
    {K::TurnSpeed, "SPEED_ROT",
     {"SPEED_ROT", "ROTATE_SPEED", "ROTATION_SPEED", "ROTATING_SPEED", "ROTATING SPEED"}, Field,
     V::Numbers, 1, 1, "a turning speed"},
};

// In #LIGHTS, beside the lights' own COLOR lines.
constexpr SmField kAmbient[] = {
    {K::AmbientColor, "COLOR", {"AMBIENTCOLOR", "AMBIENT_COLOR", "AMBIENTCOLOUR"}, Field,
     V::Numbers, 3, 4, "r, g, b[, a]", false, "AmbientColor"},
    {K::AmbientWeight, "WEIGHT", {"AMBIENTWEIGHT", "AMBIENT_WEIGHT"}, Field, V::Numbers, 1, 1,
     "a weight", false, "AmbientWeight"},
};

constexpr SmField kFog[] = {
    {K::FogColor, "COLOR", {"FOG_COLOR", "COLOR", "COLOUR"}, Field, V::Numbers, 3, 4,
     "r, g, b[, a]"},
    {K::FogStart, "START", {"FOG_START", "START"}, Field, V::Numbers, 1, 1, "a distance"},
    {K::FogRange, "RANGE", {"FOG_RANGE", "RANGE", "FOG_LENGTH", "LENGTH"}, Field, V::Numbers, 1, 1,
     "a distance"},
};
// clang-format on

// How many fields lead `table`; 0 when a field follows a count or a list (refused below).
constexpr size_t fieldCount(std::span<const SmField> table) {
  size_t n = 0;
  while (n < table.size() && table[n].edited()) ++n;
  for (size_t k = n; k < table.size(); ++k)
    if (table[k].edited()) return 0;
  return n;
}
static_assert(fieldCount(kObject) > 0 && fieldCount(kLight) > 0 && fieldCount(kCamera) > 0 &&
                  fieldCount(kAmbient) > 0 && fieldCount(kFog) > 0,
              "a record's fields come before its counts and lists");

bool isTwoWords(const char* spelling) {
  return std::string_view(spelling).find(' ') != std::string_view::npos;
}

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

const KeyTable<SmSectionInfo>& smSections() {
  static constexpr SmSectionInfo kSections[] = {
      {"#Objects", "OBJECT*", SmSection::Objects, Purpose::General},
      {"#Terrain", "TERRAIN*", SmSection::Objects, Purpose::Terrain},
      {"#Skybox", "SKYBOX*|SKY BOX*", SmSection::Objects, Purpose::Skybox},
      {"#Fire", "FIRE*", SmSection::Objects, Purpose::Fire},
      {"#LIGHTS", "LIGHT*", SmSection::Lights, Purpose::General},
      {"#CAMERA", "CAMERA*", SmSection::Camera, Purpose::General},
      {"#FOG", "FOG", SmSection::Fog, Purpose::General},
  };
  static const KeyTable<SmSectionInfo> table{std::span<const SmSectionInfo>(kSections)};
  return checkedTable(table, "SM.txt section");
}

SmSection smSectionOf(std::string_view name, Purpose* purpose) {
  const SmSectionInfo* s = smSections().find(name);
  if (purpose) *purpose = s ? s->purpose : Purpose::General;
  return s ? s->section : SmSection::None;
}

std::span<const SmField> smKeywords(SmRecord record) {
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

std::span<const SmField> smFields(SmRecord record) {
  const std::span<const SmField> all = smKeywords(record);
  return all.first(fieldCount(all));
}

const SmField* findSmKeyword(SmRecord record, std::string_view keyword) {
  for (const SmField& f : smKeywords(record))
    for (const char* k : f.keywords)
      if (iequals(keyword, k) && !isTwoWords(k)) return &f;
  return nullptr;
}

const SmField* findSmField(SmRecord record, std::string_view keyword, bool asKey) {
  for (const SmField& f : smFields(record)) {
    if (asKey && iequals(keyword, f.name)) return &f;
    for (const char* k : f.keywords)
      if (iequals(keyword, k) && !isTwoWords(k)) return &f;
  }
  return nullptr;
}

const SmField* findHeaderlessFog(std::string_view keyword) {
  const SmField* f = findSmKeyword(SmRecord::Fog, keyword);
  return f && upper(keyword).starts_with("FOG_") ? f : nullptr;
}

std::string smKeywordOf(SmRecord record, const Line& line, size_t& last) {
  last = 0;
  std::string first = keywordOf(line.tokens[0]);
  if (line.tokens.size() < 2) return first;
  const std::string two = first + " " + upper(line.tokens[1].text);
  for (const SmField& f : smKeywords(record))
    for (const char* k : f.keywords)
      if (two == k) {
        last = 1;
        return f.name;
      }
  return first;
}

const char* smKeywordHint(SmRecord record) {
  switch (record) {
    case SmRecord::Object:
      return "MODEL, NUM_TEXTURES, TEXTURE, NUM_CUBE_TEXTURES, CUBETEX, SHADER, NUM_LIGHTS, LIGHT, "
             "NUM_SPECIFIC_PARAMETER, SPECULAR_POWER, AMBIENT_WEIGHT, POSITION, ROTATION, SCALE, "
             "TILING_FACTOR, TYPE, HEIGHTMAP, VISIBLE, CAST_SHADOW, RECEIVE_SHADOW, FOG_START, "
             "FOG_LENGTH or FOG_COLOR";
    case SmRecord::Light:
      return "POS/DIR, TYPE, COLOR, MOVING, RADIUS, SPEED, SPECULAR_COLOR, SPOT_DIRECTION, "
             "SPOT_ANGLE, RANGE, SHADOW, SHADOW_SIZE, SHADOW_SOFTNESS or OBJECT";
    case SmRecord::Camera:
      return "POSITION, TARGET, UP, NEAR, FAR, FOV, ASPECT, SPEED or SPEED_ROT";
    case SmRecord::Fog:
      return "FOG_COLOR, FOG_START or FOG_RANGE";
    case SmRecord::Ambient:
      break;
  }
  return "";
}

}  // namespace phong
