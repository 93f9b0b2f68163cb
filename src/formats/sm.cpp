#include "formats/sm.h"

#include <cmath>

#include "formats/sm_fields.h"
#include "formats/text.h"

namespace phong {

const char* lightTypeName(LightType t) {
  switch (t) {
    case LightType::Directional: return "DIRECTIONAL";
    case LightType::Point: return "POINT";
    case LightType::Spot: return "SPOT";
  }
  return "?";
}

namespace {

using Section = SmSection;

bool isOneOf(const std::string& k, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (k == n) return true;
  return false;
}

const char* kObjectKeywords =
    "MODEL, NUM_TEXTURES, TEXTURE, NUM_CUBE_TEXTURES, CUBETEX, SHADER, NUM_LIGHTS, LIGHT, "
    "NUM_SPECIFIC_PARAMETER, SPECULAR_POWER, AMBIENT_WEIGHT, POSITION, ROTATION, SCALE, "
    "TILING_FACTOR, TYPE, HEIGHTMAP, VISIBLE, FOG_START, FOG_LENGTH or FOG_COLOR";
const char* kLightKeywords =
    "POS/DIR, TYPE, COLOR, MOVING, RADIUS, SPEED, SPECULAR_COLOR, SPOT_DIRECTION, SPOT_ANGLE, "
    "RANGE or OBJECT";
const char* kCameraKeywords =
    "POSITION, TARGET, UP, NEAR, FAR, FOV, ASPECT, SPEED or SPEED_ROT";
const char* kFogKeywords = "FOG_COLOR, FOG_START or FOG_RANGE";

const std::initializer_list<const char*> kParameterNames = {"SPECULAR_POWER", "REFLECTIVITY",
                                                            "REFRACTION_INDEX", "FIRE_DMAX",
                                                            "HEIGHT_SCALE"};

// The keyword group of a line an object takes at most once (aliases share one), or nullptr.
const char* objectOnce(const std::string& k) {
  for (const char* g : {"MODEL", "SHADER", "POSITION", "ROTATION", "SCALE", "HEIGHTMAP", "VISIBLE",
                        "AMBIENT_WEIGHT", "TYPE", "NUM_SPECIFIC_PARAMETER", "SPECULAR_POWER",
                        "REFLECTIVITY", "REFRACTION_INDEX", "FIRE_DMAX", "HEIGHT_SCALE"})
    if (k == g) return g;
  if (isOneOf(k, {"NUM_TEXTURES", "TEXTURES"})) return "NUM_TEXTURES";
  if (isOneOf(k, {"NUM_CUBE_TEXTURES", "CUBETEXTURES", "NUM_CUBETEXTURES"})) return "NUM_CUBE_TEXTURES";
  if (isOneOf(k, {"NUM_LIGHTS", "LIGHTS"})) return "NUM_LIGHTS";
  if (isOneOf(k, {"TILING_FACTOR", "TILING"})) return "TILING_FACTOR";
  if (k == "HEIGHT_MAP") return "HEIGHTMAP";
  if (k == "NUM_SPECIFIC_PARAMETERS") return "NUM_SPECIFIC_PARAMETER";
  return nullptr;
}

// The same for a light record.
const char* lightOnce(const std::string& k) {
  if (isOneOf(k, {"POS/DIR", "POS_DIR", "POSDIR", "POSITION", "DIRECTION", "POS", "DIR"}))
    return "POS/DIR";
  if (isOneOf(k, {"COLOR", "COLOUR", "DIFFUSE_COLOR"})) return "COLOR";
  if (isOneOf(k, {"SPECULAR_COLOR", "SPECULAR_COLOUR"})) return "SPECULAR_COLOR";
  if (isOneOf(k, {"MOVING", "MOVE", "MOTION"})) return "MOVING";
  for (const char* g : {"TYPE", "RADIUS", "SPEED", "SPOT_DIRECTION", "SPOT_ANGLE", "RANGE", "OBJECT"})
    if (k == g) return g;
  return nullptr;
}

struct Count {
  long long value = 0;
  Place place;
  std::string keyword;
};

struct PendingObject {
  ObjectDesc desc;
  std::optional<Count> textures, cubes, lights, parameters;
  long long parameterLinesLeft = 0;
  int parameterLines = 0;
  // Lines seen but malformed (already reported): not reported again as missing or miscounted.
  bool modelLine = false, shaderLine = false;
  int badTextureLines = 0, badCubeLines = 0, badLightLines = 0;
  std::optional<Place> fogStart, fogRange, fogColor;
  std::map<std::string, Place> once;  // first line of each objectOnce group
};

struct PendingLight {
  LightDesc desc;
  // Set by the line's keyword, so a malformed line is not also reported as missing.
  bool hasType = false, hasPos = false, hasColor = false, motionGiven = false;
  bool posRead = false;  // the POS/DIR line parsed
  Place motionPlace, posPlace;
  std::map<std::string, Place> once;  // first line of each lightOnce group
};

class SmParser {
 public:
  SmParser(std::string_view text, std::string_view file, Diagnostics& out)
      : text_(text), report_(out, std::string(file), text) {}

  SmFile run() {
    readLines(text_, report_, [this](const Line& line) { onLine(line); });
    endSection();
    return std::move(sm_);
  }

 private:
  void onLine(const Line& line) {
    afterABreak_ = line.number > lastLine_ + 1;  // blank or comment lines before it
    lastLine_ = line.number;
    if (isHeader(line)) {
      endSection();
      auto opened = openSection(line, report_, smSections(), "SM.txt",
                                "#Objects, #LIGHTS, #CAMERA, #Cameras or #FOG (or #Terrain, "
                                "#Skybox, #Fire object lists)");
      if (!opened) {
        skipping_ = true;
        return;
      }
      header_ = std::move(opened->first);
      section_ = opened->second->section;
      purpose_ = opened->second->purpose;
      headerLine_ = line.number;
      records_ = 0;
      skipping_ = false;
      if (section_ == Section::Camera && header_.name == "CAMERA") {
        // A single camera without an ID record.
        sm_.cameras.emplace_back();
        sm_.cameras.back().place = {line.number, line.tokens[0].col, line.tokens[0].width()};
        cameraOpen_ = true;
      }
      if (section_ == Section::Fog) {
        if (headerlessFog_)
          report_.error(line.number, line.tokens[0].col, line.tokens[0].width(),
                        "#FOG after FOG_* lines outside any #FOG section (line " +
                            std::to_string(sm_.fog->place.line) +
                            "): expected the fog in one place");
        sm_.fog = FogDesc{};
        sm_.fog->place = {line.number, line.tokens[0].col, line.tokens[0].width()};
      }
      return;
    }
    if (skipping_ || freeText_) return;
    if (section_ == Section::None) {
      if (!reportedNoSection_)
        report_.error(line.number, line.tokens[0].col, line.tokens[0].width(),
                      "expected a section header such as '#Objects: 1' before '" +
                          std::string(line.tokens[0].text) + "'");
      reportedNoSection_ = true;
      return;
    }
    std::string kw = keywordOf(line.tokens[0]);
    // "MOVING SPEED 10", "ROTATING SPEED 1": camera speeds spelt in two words.
    size_t kwIndex = 0;
    if (section_ == Section::Camera && line.tokens.size() > 1 && isOneOf(kw, {"MOVING", "ROTATING"}) &&
        iequals(line.tokens[1].text, "SPEED")) {
      kw = kw == "MOVING" ? "SPEED" : "SPEED_ROT";
      kwIndex = 1;
    }
    Args args(line, kwIndex, report_);
    if (kw == "ID") {
      startRecord(line, args);
      return;
    }
    if ((section_ == Section::Camera || section_ == Section::Lights) &&
        isOneOf(kw, {"FOG_START", "FOG_LENGTH", "FOG_RANGE", "FOG_COLOR"})) {
      headerlessFog(kw, args);
      return;
    }
    switch (section_) {
      case Section::Objects: objectLine(kw, args, line); break;
      case Section::Lights: lightLine(kw, args, line); break;
      case Section::Camera: cameraLine(kw, args, line); break;
      case Section::Fog: fogLine(kw, args, sm_.fog.value(), kFogKeywords); break;
      case Section::None: break;
    }
  }

  void startRecord(const Line& line, Args& args) {
    endRecord();
    ++records_;  // a record, even when its ID is malformed: the count check stays quiet
    std::optional<IdRef> id = args.id();
    if (!id) {
      skipRecord_ = true;
      return;
    }
    skipRecord_ = false;
    RecordHead head;
    head.id = id->id;
    head.place = {line.number, line.tokens[0].col, line.endCol() - line.tokens[0].col};
    head.purpose = purpose_;
    if (!args.atEnd())
      head.label = std::string(line.span(args.position(), line.tokens.size() - 1));
    else
      head.label = std::string(line.comment);
    switch (section_) {
      case Section::Objects:
        object_.emplace();
        object_->desc.head = head;
        break;
      case Section::Lights:
        light_.emplace();
        light_->desc.head = head;
        break;
      case Section::Camera:
        if (!cameraOpen_ || cameraHasId_) sm_.cameras.emplace_back();
        cameraOpen_ = true;
        cameraHasId_ = true;
        sm_.cameras.back().place = head.place;
        break;
      case Section::Fog:
        report_.error(line.number, line.tokens[0].col, 2, "#FOG takes no ID records: expected " +
                                                             std::string(kFogKeywords));
        break;
      case Section::None: break;
    }
  }

  bool needRecord(const Line& line, const char* what) {
    if (skipRecord_) return false;
    report_.error(line.number, line.tokens[0].col, line.tokens[0].width(),
                  std::string("expected 'ID n' to start ") + what + " in " + header_.spelled +
                      ", found '" + std::string(line.tokens[0].text) + "'");
    skipRecord_ = true;
    return false;
  }

  // A second line of a keyword the record takes once would silently replace the first: an error.
  bool firstOf(std::map<std::string, Place>& once, const char* group, const Args& args,
               const std::string& kw, const std::string& record) {
    const Place at = args.keywordPlace();
    auto [first, fresh] = once.emplace(group, at);
    if (fresh) return true;
    report_.error(at.line, at.col, at.length,
                  "a second " + kw + " line in " + record + ": expected one " + group +
                      " line per record");
    report_.note(first->second.line, first->second.col, first->second.length,
                 "the first " + std::string(group) + " line of " + record + " is here");
    return false;
  }

  void unknown(Args& args, const char* where, const char* expected) {
    Place at = args.keywordPlace();
    // Past the counted records and a blank line: the author's notes, which the original
    // readers, stopping after the count, never read.
    if (afterABreak_ && header_.count && records_ == *header_.count && records_ > 0) {
      freeText_ = true;
      report_.warning(at.line, at.col, at.length,
                      "text after the last of the " + std::to_string(*header_.count) +
                          " records of " + header_.spelled +
                          ", past a blank line (not a record line): ignored up to the next "
                          "section header, as the original reader stopped after its count");
      return;
    }
    report_.error(at.line, at.col, at.length,
                  "unknown keyword '" + std::string(args.keyword().text) + "' in " + where +
                      ": expected " + expected);
  }

  std::optional<Count> count(Args& args, const std::string& kw) {
    Place at = args.keywordPlace();
    if (const Token* t = args.peek()) at = args.placeOf(*t);
    std::optional<long long> n = args.integer("a count");
    if (!n || !args.end()) return std::nullopt;
    if (*n < 0) {
      report_.error(at.line, at.col, at.length,
                    kw + " " + std::to_string(*n) + " is negative: expected a count of 0 or more");
      return std::nullopt;
    }
    return Count{*n, at, kw};
  }

  std::optional<IdRef> idLine(Args& args) {
    std::optional<IdRef> id = args.id();
    if (!id || !args.end()) return std::nullopt;
    return id;
  }

  std::optional<glm::vec3> vec3Line(Args& args, const char* what) {
    std::optional<glm::vec4> v = args.vector(3, 3, what);
    if (!v || !args.end()) return std::nullopt;
    return glm::vec3(*v);
  }

  std::optional<glm::vec4> colorLine(Args& args) {
    std::optional<glm::vec4> v = args.vector(3, 4, "r, g, b[, a]", glm::vec4(1.0f));
    if (!v || !args.end()) return std::nullopt;
    return v;
  }

  std::optional<float> numberLine(Args& args, const char* what) {
    std::optional<float> v = args.number(what);
    if (!v || !args.end()) return std::nullopt;
    return v;
  }

  void objectLine(std::string kw, Args& args, const Line& line) {
    if (kw == "SPEC_POWER") kw = "SPECULAR_POWER";  // a short spelling of the same parameter
    if (!object_) {
      needRecord(line, "an object");
      return;
    }
    PendingObject& o = *object_;
    ObjectDesc& d = o.desc;
    if (o.parameterLinesLeft > 0) {
      --o.parameterLinesLeft;
      bool known = isOneOf(kw, kParameterNames);
      if (!known && args.peek() && args.position() + 1 == line.tokens.size()) {
        Place at = args.keywordPlace();
        ++o.parameterLines;
        std::optional<float> v = numberLine(args, "the parameter's value");
        if (!v) return;
        report_.warning(at.line, at.col, at.length,
                        "unknown specific parameter '" + std::string(args.keyword().text) +
                            "' (known: SPECULAR_POWER, REFLECTIVITY, REFRACTION_INDEX, FIRE_DMAX, "
                            "HEIGHT_SCALE): kept, but nothing reads it");
        d.parameters[kw] = *v;
        return;
      }
      if (!known) o.parameterLinesLeft = 0;  // the block ended early: the count check reports it
    }
    if (const char* group = objectOnce(kw);
        group && !firstOf(o.once, group, args, kw, "object " + std::to_string(d.head.id)))
      return;
    if (kw == "MODEL") {
      o.modelLine = true;
      if (auto id = idLine(args)) d.model = id;
    } else if (isOneOf(kw, {"NUM_TEXTURES", "TEXTURES"})) {
      o.textures = count(args, kw);
    } else if (kw == "TEXTURE") {
      if (auto id = idLine(args)) d.textures.push_back(*id);
      else ++o.badTextureLines;
    } else if (isOneOf(kw, {"NUM_CUBE_TEXTURES", "CUBETEXTURES", "NUM_CUBETEXTURES"})) {
      o.cubes = count(args, kw);
    } else if (isOneOf(kw, {"CUBETEX", "CUBE_TEXTURE", "CUBETEXTURE"})) {
      if (auto id = idLine(args)) d.cubeTextures.push_back(*id);
      else ++o.badCubeLines;
    } else if (kw == "SHADER") {
      o.shaderLine = true;
      if (auto id = idLine(args)) d.shader = id;
    } else if (isOneOf(kw, {"NUM_LIGHTS", "LIGHTS"})) {
      o.lights = count(args, kw);
    } else if (kw == "LIGHT") {
      if (auto id = idLine(args)) d.lights.push_back(*id);
      else ++o.badLightLines;
    } else if (isOneOf(kw, {"NUM_SPECIFIC_PARAMETER", "NUM_SPECIFIC_PARAMETERS"})) {
      o.parameters = count(args, kw);
      if (o.parameters) o.parameterLinesLeft = o.parameters->value;
    } else if (isOneOf(kw, kParameterNames)) {
      ++o.parameterLines;
      const Token* t = args.peek();
      if (auto v = numberLine(args, "a value")) {
        if (kw == "SPECULAR_POWER" && *v <= 0) {
          const Place at = args.placeOf(*t);
          report_.error(at.line, at.col, at.length,
                        "SPECULAR_POWER " + std::string(t->text) +
                            " is out of range: expected a shininess exponent greater than 0");
        }
        d.parameters[kw] = *v;
      }
    } else if (kw == "AMBIENT_WEIGHT") {
      const Token* t = args.peek();
      if (auto w = numberLine(args, "a weight")) {
        const Place at = args.placeOf(*t);
        if (*w < 0 || *w > 1)
          report_.error(at.line, at.col, at.length,
                        "AMBIENT_WEIGHT " + std::string(t->text) +
                            " is out of range: expected a weight from 0 to 1");
        d.ambientWeight = *w;
      }
    } else if (kw == "POSITION") {
      if (auto v = vec3Line(args, "x, y, z")) d.position = *v;
    } else if (kw == "ROTATION") {
      d.rotationPlace = args.keywordPlace();
      if (auto v = vec3Line(args, "x, y, z angles")) d.rotation = *v;
    } else if (kw == "SCALE") {
      if (auto v = vec3Line(args, "x, y, z")) d.scale = *v;
    } else if (isOneOf(kw, {"TILING_FACTOR", "TILING"})) {
      if (auto v = numberLine(args, "a tiling factor")) d.tiling = *v;
    } else if (kw == "TYPE") {
      if (line.tokens.size() < 2)
        args.missing("a word");
      else
        d.type = std::string(line.span(1, line.tokens.size() - 1));
    } else if (isOneOf(kw, {"HEIGHTMAP", "HEIGHT_MAP"})) {
      if (auto id = idLine(args)) d.heightMap = id;
    } else if (kw == "VISIBLE") {
      Place at = args.keywordPlace();
      std::optional<long long> v = args.integer("0 or 1");
      if (v && args.end()) {
        if (*v != 0 && *v != 1)
          report_.error(at.line, at.col, at.length, "expected 0 or 1 after VISIBLE, found " + std::to_string(*v));
        d.visible = *v == 1;
      }
    } else if (isOneOf(kw, {"FOG_START", "FOG_LENGTH", "FOG_RANGE", "FOG_COLOR"})) {
      if (!d.fog) {
        d.fog = FogDesc{};
        d.fog->place = args.keywordPlace();
      }
      fogLine(kw, args, *d.fog, kObjectKeywords);
    } else {
      unknown(args, "an object record", kObjectKeywords);
    }
  }

  // FOG_START / FOG_LENGTH / FOG_COLOR lines among (usually after) the cameras or lights, with no
  // #FOG header: the scene's fog, as the programs that read them used it.
  void headerlessFog(const std::string& kw, Args& args) {
    const Place at = args.keywordPlace();
    if (!headerlessFog_) {
      if (sm_.fog) {
        report_.error(at.line, at.col, at.length,
                      kw +
                          " outside #FOG, but the scene's fog is already given by the #FOG section "
                          "at line " +
                          std::to_string(sm_.fog->place.line) + ": expected the fog in one place");
        return;
      }
      headerlessFog_ = true;
      sm_.fog = FogDesc{};
      sm_.fog->place = at;
      report_.warning(at.line, at.col, at.length,
                      kw + " in " + header_.spelled +
                          ", with no #FOG header: read as the scene's linear fog (white where no "
                          "FOG_COLOR line gives its colour); put '#FOG' before it to say so");
    }
    fogLine(kw, args, *sm_.fog, kFogKeywords);
  }

  void fogLine(const std::string& kw, Args& args, FogDesc& fog, const char* expected) {
    if (isOneOf(kw, {"FOG_COLOR", "COLOR", "COLOUR"})) {
      if (auto c = colorLine(args)) fog.color = *c;
    } else if (isOneOf(kw, {"FOG_START", "START"})) {
      if (auto v = numberLine(args, "a distance")) fog.start = *v;
    } else if (isOneOf(kw, {"FOG_RANGE", "RANGE", "FOG_LENGTH", "LENGTH"})) {
      Place at = args.keywordPlace();
      if (auto v = numberLine(args, "a distance")) {
        if (*v <= 0)
          report_.error(at.line, at.col, at.length,
                        kw + " must be greater than 0 (the distance over which fog thickens)");
        fog.range = *v;
      }
    } else {
      unknown(args, section_ == Section::Fog ? "#FOG" : "an object record", expected);
    }
  }

  void lightLine(const std::string& kw, Args& args, const Line& line) {
    if (isOneOf(kw, {"AMBIENTCOLOR", "AMBIENT_COLOR", "AMBIENTCOLOUR"})) {
      if (auto c = colorLine(args)) sm_.ambientColor = glm::vec3(*c);
      return;
    }
    if (isOneOf(kw, {"AMBIENTWEIGHT", "AMBIENT_WEIGHT"})) {
      const Token* t = args.peek();
      if (auto w = numberLine(args, "a weight")) {
        const Place at = args.placeOf(*t);
        if (*w < 0 || *w > 1)
          report_.error(at.line, at.col, at.length,
                        "AMBIENTWEIGHT " + std::string(t->text) +
                            " is out of range: expected a weight from 0 to 1");
        sm_.ambientWeight = *w;
      }
      return;
    }
    if (isOneOf(kw, {"LIGHTSCOUNT", "LIGHTS_COUNT", "NUM_LIGHTS", "LIGHTCOUNT"})) {
      if (auto c = count(args, kw)) {
        if (header_.count && *header_.count != c->value) {
          report_.error(c->place.line, c->place.col, c->place.length,
                        kw + " " + std::to_string(c->value) + " disagrees with the header's count " +
                            std::to_string(*header_.count));
        }
        header_.count = c->value;
        headerLine_ = c->place.line;
        header_.countCol = c->place.col;
        header_.spelled = std::string(line.tokens[0].text);
      }
      return;
    }
    if (!light_) {
      needRecord(line, "a light");
      return;
    }
    PendingLight& l = *light_;
    LightDesc& d = l.desc;
    if (const char* group = lightOnce(kw);
        group && !firstOf(l.once, group, args, kw, "light " + std::to_string(d.head.id)))
      return;
    if (isOneOf(kw, {"POS/DIR", "POS_DIR", "POSDIR", "POSITION", "DIRECTION", "POS", "DIR"})) {
      l.hasPos = true;
      l.posPlace = {line.number, line.tokens[0].col, line.endCol() - line.tokens[0].col};
      if (auto v = vec3Line(args, "x, y, z")) {
        d.posDir = *v;
        l.posRead = true;
      }
    } else if (kw == "TYPE") {
      l.hasType = true;
      const Token* t = args.peek();
      std::optional<std::string_view> w = args.word("a light type (DIRECTIONAL, POINT or SPOT)");
      if (!w || !args.end()) return;
      std::string u = upper(*w);
      if (isOneOf(u, {"DIRECTIONAL", "DIRECTION", "0"})) d.type = LightType::Directional;
      else if (isOneOf(u, {"POINT", "1"})) d.type = LightType::Point;
      else if (isOneOf(u, {"SPOT", "2"})) d.type = LightType::Spot;
      else {
        Place at = args.placeOf(*t);
        report_.error(at.line, at.col, at.length,
                      "unknown light type '" + std::string(*w) +
                          "': expected DIRECTIONAL, POINT or SPOT (or 0, 1, 2)");
        return;
      }
    } else if (isOneOf(kw, {"COLOR", "COLOUR", "DIFFUSE_COLOR"})) {
      l.hasColor = true;
      if (auto c = colorLine(args)) d.color = *c;
    } else if (isOneOf(kw, {"SPECULAR_COLOR", "SPECULAR_COLOUR"})) {
      if (auto c = colorLine(args)) d.specularColor = glm::vec3(*c);
    } else if (isOneOf(kw, {"MOVING", "MOVE", "MOTION"})) {
      const Token* t = args.peek();
      std::optional<std::string_view> w = args.word("a motion (NONE or CIRCLE)");
      if (!w || !args.end()) return;
      std::string u = upper(*w);
      if (isOneOf(u, {"NONE", "0"})) d.motion = Motion::None;
      else if (isOneOf(u, {"CIRCLE", "1"})) d.motion = Motion::Circle;
      else {
        Place at = args.placeOf(*t);
        report_.error(at.line, at.col, at.length,
                      "unknown motion '" + std::string(*w) + "': expected NONE or CIRCLE (or 0, 1)");
        return;
      }
      l.motionGiven = true;
      l.motionPlace = args.keywordPlace();
    } else if (kw == "RADIUS") {
      if (auto v = numberLine(args, "a radius")) d.radius = *v;
    } else if (kw == "SPEED") {
      if (auto v = numberLine(args, "a speed in degrees per second")) d.speed = *v;
    } else if (kw == "SPOT_DIRECTION") {
      Place at = args.keywordPlace();
      if (auto v = vec3Line(args, "x, y, z")) {
        if (*v == glm::vec3(0.0f))
          report_.error(at.line, at.col, at.length, "SPOT_DIRECTION is zero: expected a direction");
        d.spotDirection = *v;
      }
    } else if (kw == "SPOT_ANGLE") {
      Place at = args.keywordPlace();
      std::optional<glm::vec4> v = args.vector(2, 2, "inner, outer angles in degrees");
      if (!v || !args.end()) return;
      if (!((*v)[0] >= 0 && (*v)[0] <= (*v)[1] && (*v)[1] < 180))
        report_.error(at.line, at.col, at.length,
                      "SPOT_ANGLE inner, outer: expected 0 <= inner <= outer < 180 degrees");
      d.spotInner = (*v)[0];
      d.spotOuter = (*v)[1];
    } else if (kw == "RANGE") {
      Place at = args.keywordPlace();
      if (auto v = numberLine(args, "a distance")) {
        if (*v <= 0) report_.error(at.line, at.col, at.length, "RANGE must be greater than 0");
        d.range = *v;
      }
    } else if (kw == "OBJECT") {
      if (auto id = idLine(args)) d.object = id->id;
    } else {
      unknown(args, "a light record", kLightKeywords);
    }
  }

  void cameraLine(const std::string& kw, Args& args, const Line& line) {
    if (!cameraOpen_) {
      needRecord(line, "a camera");
      return;
    }
    CameraDesc& c = sm_.cameras.back();
    Place at = args.keywordPlace();
    // Out-of-range values are reported at the value, as written.
    const Token* value = args.peek();
    const Place valueAt = value ? args.placeOf(*value) : at;
    const std::string written = kw + " " + (value ? std::string(value->text) : "");
    auto positive = [&](const char* what, float& into) {
      if (auto v = numberLine(args, what)) {
        if (*v <= 0)
          report_.error(valueAt.line, valueAt.col, valueAt.length,
                        written + " is out of range: expected " + what + " greater than 0");
        into = *v;
      }
    };
    if (isOneOf(kw, {"POSITION", "POS"})) {
      c.positionPlace = at;
      if (auto v = vec3Line(args, "x, y, z")) c.position = *v;
    } else if (kw == "TARGET") {
      c.targetPlace = at;
      if (auto v = vec3Line(args, "x, y, z")) c.target = *v;
    } else if (kw == "UP") {
      c.upPlace = at;
      if (auto v = vec3Line(args, "x, y, z")) c.up = *v;
    } else if (kw == "NEAR") {
      c.nearPlace = valueAt;
      positive("a distance", c.nearPlane);
    } else if (kw == "FAR") {
      c.farPlace = valueAt;
      positive("a distance", c.farPlane);
    } else if (isOneOf(kw, {"FOV", "FOVY"})) {
      if (auto v = numberLine(args, "an angle")) {
        float fov = *v;
        if (fov > 3.14159265f && fov < 180.0f) {
          report_.warning(at.line, at.col, at.length,
                          kw + " " + std::string(line.tokens[1].text) +
                              " is above pi: read as degrees (" +
                              // Rounded, not cut: 45 degrees is 0.7854 radians.
                              std::to_string(std::round(fov * 3.14159265f / 180.0f * 1e4f) / 1e4f)
                                  .substr(0, 6) +
                              " radians)");
          fov = fov * 3.14159265f / 180.0f;
        }
        if (!(fov > 0 && fov < 3.14159265f))
          report_.error(valueAt.line, valueAt.col, valueAt.length,
                        written + " is out of range: expected a vertical field of view between 0 "
                                  "and pi radians (or, above pi, below 180 degrees)");
        c.fovY = fov;
      }
    } else if (kw == "ASPECT") {
      float a = 0;
      positive("a width / height ratio", a);
      c.aspect = a;
    } else if (isOneOf(kw, {"SPEED", "MOVE_SPEED", "MOVING_SPEED"})) {
      positive("a speed", c.speed);
    } else if (isOneOf(kw, {"SPEED_ROT", "ROTATE_SPEED", "ROTATION_SPEED", "ROTATING_SPEED"})) {
      positive("a turning speed", c.rotationSpeed);
    } else {
      unknown(args, "the camera", kCameraKeywords);
    }
  }

  void checkCount(const std::optional<Count>& c, size_t found, const char* lines, int id) {
    if (!c || static_cast<size_t>(c->value) == found) return;
    report_.error(c->place.line, c->place.col, c->place.length,
                  c->keyword + " " + std::to_string(c->value) + " but " + std::to_string(found) +
                      " " + lines + " line(s) follow in object " + std::to_string(id));
  }

  void endObject() {
    PendingObject o = std::move(*object_);
    object_.reset();
    ObjectDesc& d = o.desc;
    const int id = d.head.id;
    if (!d.model) {
      if (!o.modelLine)
        report_.error(d.head.place.line, d.head.place.col, 2,
                      "object " + std::to_string(id) + " has no MODEL line: expected MODEL id");
      return;
    }
    if (!d.shader) {
      if (!o.shaderLine)
        report_.error(d.head.place.line, d.head.place.col, 2,
                      "object " + std::to_string(id) + " has no SHADER line: expected SHADER id");
      return;
    }
    // CUBETEXTURES 1, TEXTURES 0, then TEXTURE n: the cube ID given with the 2D keyword.
    if (o.cubes && o.cubes->value > 0 && d.cubeTextures.empty() && o.textures &&
        o.textures->value == 0 && d.textures.size() == static_cast<size_t>(o.cubes->value)) {
      const IdRef& t = d.textures.front();
      report_.warning(t.place.line, 1, t.place.col + t.place.length - 1,
                      "TEXTURE " + std::to_string(t.id) + " follows " + o.cubes->keyword + " " +
                          std::to_string(o.cubes->value) + " and " + o.textures->keyword +
                          " 0: read as cube texture " + std::to_string(t.id) + " (write CUBETEX " +
                          std::to_string(t.id) + ")");
      d.cubeTextures = std::move(d.textures);
      d.textures.clear();
    }
    if (o.cubes && o.cubes->value == 1 && d.cubeTextures.empty()) {
      d.impliedCube = o.cubes->place;
    } else {
      checkCount(o.cubes, d.cubeTextures.size() + o.badCubeLines, "CUBETEX", id);
    }
    checkCount(o.textures, d.textures.size() + o.badTextureLines, "TEXTURE", id);
    checkCount(o.lights, d.lights.size() + o.badLightLines, "LIGHT", id);
    checkCount(o.parameters, static_cast<size_t>(o.parameterLines), "parameter", id);
    for (const ObjectDesc& other : sm_.objects)
      if (other.head.id == id && other.head.purpose == d.head.purpose) {
        report_.error(d.head.place.line, d.head.place.col, 2,
                      "duplicate object ID " + std::to_string(id) + " in " + header_.spelled);
        report_.note(other.head.place.line, other.head.place.col, 2,
                     "ID " + std::to_string(id) + " was first defined here");
        return;
      }
    sm_.objects.push_back(std::move(d));
  }

  void endLight() {
    PendingLight l = std::move(*light_);
    light_.reset();
    LightDesc& d = l.desc;
    const std::string id = std::to_string(d.head.id);
    const Place& at = d.head.place;
    if (!l.hasType || !l.hasPos || !l.hasColor) {
      report_.error(at.line, at.col, 2,
                    "light " + id + " has no " +
                        (!l.hasType ? "TYPE line: expected TYPE DIRECTIONAL, POINT or SPOT"
                                    : !l.hasPos ? "POS/DIR line: expected POS/DIR x, y, z"
                                                : "COLOR line: expected COLOR r, g, b"));
      return;
    }
    if (d.type == LightType::Directional && l.posRead && d.posDir == glm::vec3(0.0f)) {
      report_.error(l.posPlace.line, l.posPlace.col, l.posPlace.length,
                    "directional light " + id + " has direction 0, 0, 0: expected a direction");
      return;
    }
    if (d.type == LightType::Directional && d.motion == Motion::Circle) {
      report_.warning(l.motionPlace.line, l.motionPlace.col, l.motionPlace.length,
                      "directional light " + id +
                          " has MOVING CIRCLE: a direction has no position to move; it stays fixed");
      d.motion = Motion::None;
    }
    for (const LightDesc& other : sm_.lights)
      if (other.head.id == d.head.id) {
        report_.error(at.line, at.col, 2, "duplicate light ID " + id);
        report_.note(other.head.place.line, other.head.place.col, 2,
                     "ID " + id + " was first defined here");
        return;
      }
    sm_.lights.push_back(std::move(d));
  }

  void endRecord() {
    if (object_) endObject();
    if (light_) endLight();
  }

  void endSection() {
    endRecord();
    // "#CAMERA: 1" without an ID line: the section itself is its one camera.
    const long long found =
        section_ == Section::Camera && cameraOpen_ && !cameraHasId_ ? 1 : records_;
    if (section_ != Section::None && section_ != Section::Fog && header_.count &&
        *header_.count != found) {
      std::string ids;
      auto list = [&](auto& v) {
        std::vector<int> got;
        for (auto& x : v)
          if constexpr (requires { x.head; }) got.push_back(x.head.id);
        return joinIds(got);
      };
      if (section_ == Section::Lights) ids = " (IDs " + list(sm_.lights) + ")";
      report_.error(headerLine_, header_.countCol,
                    static_cast<int>(std::to_string(*header_.count).size()),
                    header_.spelled + " " + std::to_string(*header_.count) + " but " +
                        std::to_string(found) + " record(s) follow" + ids);
    }
    section_ = Section::None;
    skipRecord_ = false;
    freeText_ = false;
    cameraOpen_ = false;
    cameraHasId_ = false;
  }

  std::string_view text_;
  SourceReporter report_;
  SmFile sm_;
  Section section_ = Section::None;
  Purpose purpose_ = Purpose::General;
  SectionHeader header_;
  int headerLine_ = 0;
  long long records_ = 0;
  bool skipping_ = false;
  bool skipRecord_ = false;
  bool reportedNoSection_ = false;
  bool cameraOpen_ = false;
  bool cameraHasId_ = false;
  bool headerlessFog_ = false;
  bool afterABreak_ = false;  // the line being read follows blank or comment lines
  int lastLine_ = 0;          // the number of the last line that held something
  bool freeText_ = false;     // past the counted records, in the author's notes  // the scene's fog
                              // came from FOG_* lines without a #FOG header
  std::optional<PendingObject> object_;
  std::optional<PendingLight> light_;
};

}  // namespace

SmFile parseSm(std::string_view text, std::string_view file, Diagnostics& out) {
  return SmParser(text, file, out).run();
}

}  // namespace phong
