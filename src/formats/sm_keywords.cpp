#include "formats/sm_keywords.h"

#include <algorithm>

namespace phong {
namespace {

using enum SmUse;
using K = SmKey;
using namespace value;

const KeyTable<WordRow>& lightTypes();
const KeyTable<WordRow>& motions();

constexpr ValueSpec kSwitch = onOff();
constexpr ValueSpec kDistance = number("a distance", Range::above(0));
constexpr ValueSpec kWeight = number("a weight", Range::from(0, 1));

// Each record's keywords: its fields first (what the writer edits, in the order messages list
// them), then its counts and lists. A new keyword is a line here and its case in the reader.
// One line per keyword (two where it is long), out of clang-format's way:
// clang-format off
constexpr SmField kObject[] = {
    {K::Model, "MODEL", "MODEL", FieldOnce, id("a model ID")},
    {K::Shader, "SHADER", "SHADER", FieldOnce, id("a shader ID")},
    {K::HeightMap, "HEIGHTMAP", "HEIGHTMAP|HEIGHT MAP", FieldOnce, id("a texture ID")},
    {K::Position, "POSITION", "POSITION", FieldOnce, vec3()},
    {K::Rotation, "ROTATION", "ROTATION", FieldOnce, vec3("x, y, z angles")},
    {K::Scale, "SCALE", "SCALE", FieldOnce, vec3()},
    {K::Tiling, "TILING_FACTOR", "TILING FACTOR|TILING", FieldOnce, number("a tiling factor")},
    {K::Visible, "VISIBLE", "VISIBLE", FieldOnce, kSwitch},
    {K::AmbientWeight, "AMBIENT_WEIGHT", "AMBIENT WEIGHT", FieldOnce, kWeight},
    {K::CastShadow, "CAST_SHADOW", "CAST SHADOW|CAST SHADOWS", FieldOnce, kSwitch},
    {K::ReceiveShadow, "RECEIVE_SHADOW", "RECEIVE SHADOW|RECEIVE SHADOWS", FieldOnce, kSwitch},
    {K::Label, "TYPE", "TYPE", FieldOnce, text("a label")},
    {K::SpecularPower, "SPECULAR_POWER", "SPECULAR POWER|SPEC POWER", FieldOnce,
     number("a shininess exponent", Range::above(0)), true},
    {K::Reflectivity, "REFLECTIVITY", "REFLECTIVITY", FieldOnce, number("a value"), true},
    {K::RefractionIndex, "REFRACTION_INDEX", "REFRACTION INDEX", FieldOnce, number("a value"), true},
    {K::FireDmax, "FIRE_DMAX", "FIRE DMAX", FieldOnce, number("a value"), true},
    {K::HeightScale, "HEIGHT_SCALE", "HEIGHT SCALE", FieldOnce, number("a value"), true},
    {K::FogColor, "FOG_COLOR", "FOG COLOR", Field, color()},
    {K::FogStart, "FOG_START", "FOG START", Field, number("a distance")},
    {K::FogRange, "FOG_RANGE", "FOG RANGE|FOG LENGTH", Field, kDistance},
    {K::TextureCount, "NUM_TEXTURES", "NUM TEXTURES|#TEXTURE|TEXTURES", CountOnce, count()},
    {K::Texture, "TEXTURE", "TEXTURE", List, id("a texture ID")},
    {K::CubeCount, "NUM_CUBE_TEXTURES", "NUM CUBE TEXTURES|#CUBE TEXTURE|CUBE TEXTURES", CountOnce,
     count()},
    {K::Cube, "CUBETEX", "CUBETEX|CUBE TEXTURE", List, id("a cube texture ID")},
    {K::LightCount, "NUM_LIGHTS", "NUM LIGHTS|#LIGHT|LIGHTS", CountOnce, count()},
    {K::Light, "LIGHT", "LIGHT", List, id("a light ID")},
    {K::ParameterCount, "NUM_SPECIFIC_PARAMETER", "NUM SPECIFIC PARAMETER|#SPECIFIC PARAMETER",
     CountOnce, count()},
};

constexpr SmField kLight[] = {
    {K::PosDir, "POS/DIR", "POS/DIR|POSITION|DIRECTION|POS|DIR", FieldOnce, vec3()},
    {K::LightType, "TYPE", "TYPE", FieldOnce, words(lightTypes, "a light type", true)},
    {K::Color, "COLOR", "COLOR|DIFFUSE COLOR", FieldOnce, color()},
    {K::SpecularColor, "SPECULAR_COLOR", "SPECULAR COLOR", FieldOnce, color()},
    {K::Motion, "MOVING", "MOVING|MOVE|MOTION", FieldOnce, words(motions, "a motion", true)},
    {K::Radius, "RADIUS", "RADIUS", FieldOnce, number("a radius")},
    {K::Speed, "SPEED", "SPEED", FieldOnce, number("a speed in degrees per second")},
    {K::SpotDirection, "SPOT_DIRECTION", "SPOT DIRECTION", FieldOnce, vec3()},
    {K::SpotAngle, "SPOT_ANGLE", "SPOT ANGLE", FieldOnce,
     numbers(2, 2, "inner, outer angles in degrees")},
    {K::Range, "RANGE", "RANGE", FieldOnce, kDistance},
    {K::Shadow, "SHADOW", "SHADOW|SHADOWS", FieldOnce, kSwitch},
    {K::ShadowSize, "SHADOW_SIZE", "SHADOW SIZE", FieldOnce,
     integer("a power of two", Range::from(64, 4096))},
    {K::ShadowSoftness, "SHADOW_SOFTNESS", "SHADOW SOFTNESS", FieldOnce,
     number("a radius in texels", Range::from(0, 8))},
    {K::Object, "OBJECT", "OBJECT", FieldOnce, id("an object ID")},
    {K::LightsCount, "LIGHTSCOUNT", "LIGHTSCOUNT|#LIGHT", Count, count()},
};

constexpr SmField kCamera[] = {
    {K::Position, "POSITION", "POSITION|POS", Field, vec3()},
    {K::Target, "TARGET", "TARGET", Field, vec3()},
    {K::Up, "UP", "UP", Field, vec3()},
    {K::Near, "NEAR", "NEAR", Field, kDistance},
    {K::Far, "FAR", "FAR", Field, kDistance},
    {K::Fov, "FOV", "FOV|FOVY", Field, number("an angle")},  // radians, or degrees above pi
    {K::Aspect, "ASPECT", "ASPECT", Field, number("a width / height ratio", Range::above(0))},
    {K::Speed, "SPEED", "SPEED|MOVE SPEED|MOVING SPEED", Field,
     number("a speed", Range::above(0))},
    {K::TurnSpeed, "SPEED_ROT", "SPEED ROT|ROTATE SPEED|ROTATION SPEED|ROTATING SPEED", Field,
     number("a turning speed", Range::above(0))},
};

// In #LIGHTS, beside the lights' own COLOR lines.
constexpr SmField kAmbient[] = {
    {K::AmbientColor, "COLOR", "AMBIENTCOLOR|AMBIENT COLOR", Field, color(), false, "AmbientColor"},
    {K::AmbientWeight, "WEIGHT", "AMBIENTWEIGHT|AMBIENT WEIGHT", Field, kWeight, false,
     "AmbientWeight"},
};

constexpr SmField kFog[] = {
    {K::FogColor, "COLOR", "FOG COLOR|COLOR", Field, color()},
    {K::FogStart, "START", "FOG START|START", Field, number("a distance")},
    {K::FogRange, "RANGE", "FOG RANGE|RANGE|FOG? LENGTH", Field, kDistance},
};

constexpr SmSectionInfo kSections[] = {
    {"#Objects", "OBJECT*", SmSection::Objects, Purpose::General},
    {"#Terrain", "TERRAIN*", SmSection::Objects, Purpose::Terrain},
    {"#Skybox", "SKYBOX*|SKY BOX*", SmSection::Objects, Purpose::Skybox},
    {"#Fire", "FIRE*", SmSection::Objects, Purpose::Fire},
    {"#LIGHTS", "LIGHT*", SmSection::Lights, Purpose::General},
    {"#CAMERA", "CAMERA*", SmSection::Camera, Purpose::General},
    {"#FOG", "FOG", SmSection::Fog, Purpose::General},
};

// The words of enumerated values, in the course's order (TYPE 0 is DIRECTIONAL).
constexpr WordRow kLightTypes[] = {
    {0, "DIRECTIONAL", "DIRECTIONAL|DIRECTION"},
    {1, "POINT", "POINT"},
    {2, "SPOT", "SPOT"},
};
constexpr WordRow kMotions[] = {{0, "NONE", "NONE"}, {1, "CIRCLE", "CIRCLE"}};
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

SmRecord smRecordIn(SmSection section) {
  switch (section) {
    case SmSection::Lights:
      return SmRecord::Light;
    case SmSection::Camera:
      return SmRecord::Camera;
    case SmSection::Fog:
      return SmRecord::Fog;
    case SmSection::Objects:
    case SmSection::None:
      break;
  }
  return SmRecord::Object;
}

const KeyTable<SmSectionInfo>& smSections() { return tableOf<kSections>("SM.txt section"); }

SmSection smSectionOf(std::string_view name, Purpose* purpose) {
  const SmSectionInfo* s = smSections().find(name);
  if (purpose) *purpose = s ? s->purpose : Purpose::General;
  return s ? s->section : SmSection::None;
}

namespace {

const KeyTable<SmField>& keysOf(SmRecord record) {
  switch (record) {
    case SmRecord::Object:
      return tableOf<kObject>("SM.txt object");
    case SmRecord::Light:
      return tableOf<kLight>("SM.txt light");
    case SmRecord::Camera:
      return tableOf<kCamera>("SM.txt camera");
    case SmRecord::Ambient:
      return tableOf<kAmbient>("SM.txt ambient");
    case SmRecord::Fog:
      break;
  }
  return tableOf<kFog>("SM.txt fog");
}

const KeyTable<WordRow>& lightTypes() { return tableOf<kLightTypes>("SM.txt light type"); }
const KeyTable<WordRow>& motions() { return tableOf<kMotions>("SM.txt motion"); }

// The records whose keywords a line in a section of `record`s may hold, `record` first.
std::span<const SmRecord> readIn(SmRecord record) {
  static constexpr SmRecord kLights[] = {SmRecord::Light, SmRecord::Ambient, SmRecord::Fog};
  static constexpr SmRecord kCameras[] = {SmRecord::Camera, SmRecord::Fog};
  static constexpr SmRecord kEach[] = {SmRecord::Object, SmRecord::Light, SmRecord::Camera,
                                       SmRecord::Ambient, SmRecord::Fog};
  switch (record) {
    case SmRecord::Light:
      return kLights;
    case SmRecord::Camera:
      return kCameras;
    default:
      return std::span<const SmRecord>(kEach).subspan(static_cast<size_t>(record), 1);
  }
}

}  // namespace

std::span<const SmField> smKeywords(SmRecord record) { return keysOf(record).rows(); }

std::span<const SmField> smFields(SmRecord record) {
  const std::span<const SmField> all = smKeywords(record);
  return all.first(fieldCount(all));
}

const SmField* findSmKeyword(SmRecord record, std::string_view keyword) {
  return keysOf(record).find(keyword);
}

const SmField* findSmField(SmRecord record, std::string_view keyword, bool asKey) {
  const SmField* f = findSmKeyword(record, keyword);
  if (!f && asKey)
    for (const SmField& field : smKeywords(record))
      if (iequals(keyword, field.name)) f = &field;
  return f && f->edited() ? f : nullptr;
}

const SmField* findHeaderlessFog(std::string_view keyword) {
  const SmField* f = findSmKeyword(SmRecord::Fog, keyword);
  return f && normalKey(keyword).starts_with("FOG") ? f : nullptr;
}

std::string smKeywordOf(SmRecord record, const Line& line, size_t& last) {
  last = 0;
  for (SmRecord r : readIn(record)) {
    size_t end = 0;
    if (const SmField* f = keysOf(r).match(line, 0, end); f && end > 0) {
      last = end;
      return f->writtenKeyword();
    }
  }
  return keywordOf(line.tokens[0]);
}

std::string smKeywordHint(SmRecord record) {
  return keyList(smKeywords(record), [](const SmField& f) { return f.use != SmUse::Count; });
}

std::string smNearKeyword(SmRecord record, const Token& keyword) {
  const std::span<const SmRecord> here = readIn(record);
  for (SmRecord r : here)
    if (std::string hint = didYouMean(keysOf(r).near(keyword.text)); !hint.empty()) return hint;
  const std::string written = "'" + std::string(keyword.text) + "' is ";
  for (SmRecord other :
       {SmRecord::Object, SmRecord::Light, SmRecord::Camera, SmRecord::Ambient, SmRecord::Fog})
    if (std::find(here.begin(), here.end(), other) == here.end() && keysOf(other).find(keyword))
      switch (other) {
        case SmRecord::Camera:
          return written + "a keyword of the camera";
        case SmRecord::Ambient:
          return written + "the ambient light's, a line of #LIGHTS outside its lights";
        case SmRecord::Fog:
          return written + "a keyword of #FOG";
        default:
          return written + "a keyword of " + smRecordName(other) + " records";
      }
  using Words = const KeyTable<WordRow>& (*)();
  for (Words words : {Words(lightTypes), Words(motions), Words(switchWords)})
    if (words().find(keyword)) return written + "a value, which follows its keyword";
  return "";
}

std::vector<KeyPattern> smKeyPatterns() {
  std::vector<KeyPattern> out;
  addPatterns(out, "SM.txt section", smSections().rows());
  for (SmRecord r :
       {SmRecord::Object, SmRecord::Light, SmRecord::Camera, SmRecord::Ambient, SmRecord::Fog})
    addPatterns(out, std::string("SM.txt ") + smRecordName(r), smKeywords(r));
  addPatterns(out, "SM.txt light type", lightTypes().rows(), true);
  addPatterns(out, "SM.txt motion", motions().rows(), true);
  addPatterns(out, "on/off switch", switchWords().rows(), true);
  return out;
}

}  // namespace phong
