#include "formats/sm.h"

#include <cmath>

#include "formats/sections.h"
#include "formats/sm_keywords.h"
#include "formats/text.h"
#include "formats/values.h"

namespace phong {

const char* lightTypeName(LightType t) {
  switch (t) {
    case LightType::Directional:
      return "DIRECTIONAL";
    case LightType::Point:
      return "POINT";
    case LightType::Spot:
      return "SPOT";
  }
  return "?";
}

namespace {

using Section = SmSection;
using Key = SmKey;

// "SPECULAR_POWER, REFLECTIVITY, ...": the specific parameters an object knows.
std::string parameterNames() {
  std::string out;
  for (const SmField& f : smKeywords(SmRecord::Object))
    if (f.parameter) out += (out.empty() ? "" : ", ") + std::string(f.name);
  return out;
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
  std::map<std::string, Place> once;  // first line of each keyword given once, by its name
};

struct PendingLight {
  LightDesc desc;
  // Set by the line's keyword, so a malformed line is not also reported as missing.
  bool hasType = false, hasPos = false, hasColor = false, motionGiven = false;
  bool posRead = false;  // the POS/DIR line parsed
  Place motionPlace, posPlace;
  std::map<std::string, Place> once;  // first line of each keyword given once, by its name
};

class SmParser : public SectionReader {
 public:
  SmParser(std::string_view text, std::string_view file, Diagnostics& out)
      : SectionReader(text, file, out, "#Objects: 1") {}

  SmFile run() {
    read();
    return std::move(sm_);
  }

 private:
  void startSection(const Line& line) override {
    static const std::string expected =
        keyList(smSections().rows(),
                [](const SmSectionInfo& s) { return s.purpose == Purpose::General; }) +
        " (or " +
        keyList(smSections().rows(),
                [](const SmSectionInfo& s) { return s.purpose != Purpose::General; }) +
        " object lists)";
    const SmSectionInfo* opened = open(line, smSections(), "SM.txt", expected);
    if (!opened) return;
    section_ = opened->section;
    purpose_ = opened->purpose;
    if (section_ == Section::Camera && normalKey(header().name) == "CAMERA") {
      // A single camera without an ID record.
      sm_.cameras.emplace_back();
      sm_.cameras.back().place = {line.number, line.tokens[0].col, line.tokens[0].width()};
      cameraOpen_ = true;
    }
    if (section_ == Section::Fog) {
      if (headerlessFog_)
        report_.error(line.number, line.tokens[0].col, line.tokens[0].width(),
                      "#FOG after FOG_* lines outside any #FOG section (line " +
                          std::to_string(sm_.fog->place.line) + "): expected the fog in one place");
      sm_.fog = FogDesc{};
      sm_.fog->place = {line.number, line.tokens[0].col, line.tokens[0].width()};
    }
  }

  void sectionLine(const Line& line) override {
    size_t kwIndex = 0;
    const std::string kw = smKeywordOf(smRecordIn(section_), line, kwIndex);
    Args args(line, 0, kwIndex, report_);
    if (kw == "ID") {
      recordLine(line, args);
      return;
    }
    if (section_ == Section::Camera || section_ == Section::Lights)
      if (const SmField* fog = findHeaderlessFog(kw)) {
        headerlessFog(*fog, kw, args);
        return;
      }
    switch (section_) {
      case Section::Objects:
        objectLine(kw, args, line);
        break;
      case Section::Lights:
        lightLine(kw, args, line);
        break;
      case Section::Camera:
        cameraLine(kw, args, line);
        break;
      case Section::Fog:
        if (const SmField* f = findSmKeyword(SmRecord::Fog, kw))
          fogLine(*f, kw, args, sm_.fog.value());
        else
          unknown(args, "#FOG", SmRecord::Fog);
        break;
      case Section::None:
        break;
    }
  }

  void recordLine(const Line& line, Args& args) {
    endRecord();
    std::optional<RecordHead> head = startRecord(line, args, purpose_);
    if (!head) return;
    head->label = labelOf(line, args.position());
    switch (section_) {
      case Section::Objects:
        object_.emplace();
        object_->desc.head = *head;
        break;
      case Section::Lights:
        light_.emplace();
        light_->desc.head = *head;
        break;
      case Section::Camera:
        if (!cameraOpen_ || cameraHasId_) sm_.cameras.emplace_back();
        cameraOpen_ = true;
        cameraHasId_ = true;
        sm_.cameras.back().place = head->place;
        break;
      case Section::Fog:
        report_.error(line.number, line.tokens[0].col, 2,
                      "#FOG takes no ID records: expected " + smKeywordHint(SmRecord::Fog));
        break;
      case Section::None:
        break;
    }
  }

  // A second line of a keyword the record takes once would silently replace the first: an error.
  bool firstOf(std::map<std::string, Place>& once, const char* group, const Args& args,
               const std::string& kw, const std::string& record) {
    const Place at = args.keywordPlace();
    auto [first, fresh] = once.emplace(group, at);
    if (fresh) return true;
    report_.error(
        at.line, at.col, at.length,
        "a second " + kw + " line in " + record + ": expected one " + group + " line per record");
    report_.note(first->second.line, first->second.col, first->second.length,
                 "the first " + std::string(group) + " line of " + record + " is here");
    return false;
  }

  void unknown(Args& args, const char* where, SmRecord record) {
    if (notes(args.keywordPlace())) return;
    unknownKey(args, "keyword", where, smKeywordHint(record),
               smNearKeyword(record, args.keyword()));
  }

  // The value of `f`'s line, read as its row says (values.h); nothing when it is malformed or
  // out of range, which is reported. `kw` is the keyword as messages spell it.
  std::optional<Value> valueOf(const SmField& f, Args& args, const std::string& kw) {
    ReadOptions options;
    options.fallback = glm::vec4(1.0f);
    return readValue(args, f.value, kw, options);
  }

  static Count countOf(const Value& v, const std::string& kw) { return Count{v.integer, v.at, kw}; }

  void objectLine(const std::string& kw, Args& args, const Line& line) {
    if (!object_) {
      needRecord(line, "an object");
      return;
    }
    PendingObject& o = *object_;
    ObjectDesc& d = o.desc;
    const SmField* f = findSmKeyword(SmRecord::Object, kw);
    if (o.parameterLinesLeft > 0) {
      --o.parameterLinesLeft;
      const bool known = f && f->parameter;
      if (!known && args.peek() && args.position() + 1 == line.tokens.size()) {
        Place at = args.keywordPlace();
        ++o.parameterLines;
        std::optional<Value> v = readValue(args, value::number("the parameter's value"), kw);
        if (!v) return;
        report_.warning(at.line, at.col, at.length,
                        "unknown specific parameter '" + std::string(args.keyword().text) +
                            "' (known: " + parameterNames() + "): kept, but nothing reads it");
        d.parameters[kw] = v->number();
        return;
      }
      if (!known) o.parameterLinesLeft = 0;  // the block ended early: the count check reports it
    }
    if (!f) {
      unknown(args, "an object record", SmRecord::Object);
      return;
    }
    // A specific parameter goes by its name (SPEC_POWER is SPECULAR_POWER).
    const std::string said = f->parameter ? f->name : kw;
    if (f->once() && !firstOf(o.once, f->name, args, said, "object " + std::to_string(d.head.id)))
      return;
    // What a line says even when its value is malformed (so that it is not also missing).
    if (f->parameter) ++o.parameterLines;
    if (f->key == Key::Model) o.modelLine = true;
    if (f->key == Key::Shader) o.shaderLine = true;
    if (f->key == Key::Rotation) d.rotationPlace = args.keywordPlace();
    std::optional<Value> v = valueOf(*f, args, said);
    if (!v) {
      // A malformed line of a list still counts against the list's count.
      o.badTextureLines += f->key == Key::Texture;
      o.badCubeLines += f->key == Key::Cube;
      o.badLightLines += f->key == Key::Light;
      return;
    }
    if (f->parameter) {
      d.parameters[f->name] = v->number();
      return;
    }
    switch (f->key) {
      case Key::Model:
        d.model = v->id;
        break;
      case Key::Shader:
        d.shader = v->id;
        break;
      case Key::HeightMap:
        d.heightMap = v->id;
        break;
      case Key::TextureCount:
        o.textures = countOf(*v, kw);
        break;
      case Key::Texture:
        d.textures.push_back(v->id);
        break;
      case Key::CubeCount:
        o.cubes = countOf(*v, kw);
        break;
      case Key::Cube:
        d.cubeTextures.push_back(v->id);
        break;
      case Key::LightCount:
        o.lights = countOf(*v, kw);
        break;
      case Key::Light:
        d.lights.push_back(v->id);
        break;
      case Key::ParameterCount:
        o.parameters = countOf(*v, kw);
        o.parameterLinesLeft = v->integer;
        break;
      case Key::AmbientWeight:
        d.ambientWeight = v->number();
        break;
      case Key::Position:
        d.position = glm::vec3(v->numbers);
        break;
      case Key::Rotation:
        d.rotation = glm::vec3(v->numbers);
        break;
      case Key::Scale:
        d.scale = glm::vec3(v->numbers);
        break;
      case Key::Tiling:
        d.tiling = v->number();
        break;
      case Key::Label:
        d.type = v->text;
        break;
      case Key::Visible:
        d.visible = v->integer == 1;
        break;
      case Key::CastShadow:
        d.castShadow = v->integer == 1;
        break;
      case Key::ReceiveShadow:
        d.receiveShadow = v->integer == 1;
        break;
      case Key::FogColor:
      case Key::FogStart:
      case Key::FogRange:
        if (!d.fog) {
          d.fog = FogDesc{};
          d.fog->place = args.keywordPlace();
        }
        storeFog(*f, *v, *d.fog);
        break;
      default:
        break;  // the keys of other records
    }
  }

  // FOG_START / FOG_LENGTH / FOG_COLOR lines among (usually after) the cameras or lights, with no
  // #FOG header: the scene's fog, as the programs that read them used it.
  void headerlessFog(const SmField& f, const std::string& kw, Args& args) {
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
                      kw + " in " + header().spelled +
                          ", with no #FOG header: read as the scene's linear fog (white where no "
                          "FOG_COLOR line gives its colour); put '#FOG' before it to say so");
    }
    fogLine(f, kw, args, *sm_.fog);
  }

  // A fog line (`f` a fog field of an object or of the fog), spelt `kw`.
  void fogLine(const SmField& f, const std::string& kw, Args& args, FogDesc& fog) {
    if (std::optional<Value> v = valueOf(f, args, kw)) storeFog(f, *v, fog);
  }

  static void storeFog(const SmField& f, const Value& v, FogDesc& fog) {
    if (f.key == Key::FogColor)
      fog.color = v.numbers;
    else if (f.key == Key::FogStart)
      fog.start = v.number();
    else
      fog.range = v.number();
  }

  void lightLine(const std::string& kw, Args& args, const Line& line) {
    if (const SmField* ambient = findSmKeyword(SmRecord::Ambient, kw)) {
      ambientLine(*ambient, kw, args);
      return;
    }
    const SmField* f = findSmKeyword(SmRecord::Light, kw);
    if (f && f->key == Key::LightsCount) {
      if (std::optional<Value> v = valueOf(*f, args, kw)) {
        if (header().count && *header().count != v->integer) {
          report_.error(v->at.line, v->at.col, v->at.length,
                        kw + " " + std::to_string(v->integer) +
                            " disagrees with the header's count " +
                            std::to_string(*header().count));
        }
        recount(v->integer, v->at, std::string(line.tokens[0].text));
      }
      return;
    }
    if (!light_) {
      needRecord(line, "a light");
      return;
    }
    if (!f) {
      unknown(args, "a light record", SmRecord::Light);
      return;
    }
    PendingLight& l = *light_;
    LightDesc& d = l.desc;
    if (f->once() && !firstOf(l.once, f->name, args, kw, "light " + std::to_string(d.head.id)))
      return;
    // What a line says even when its value is malformed (so that it is not also missing).
    l.hasPos |= f->key == Key::PosDir;
    l.hasType |= f->key == Key::LightType;
    l.hasColor |= f->key == Key::Color;
    if (f->key == Key::PosDir)
      l.posPlace = {line.number, line.tokens[0].col, line.endCol() - line.tokens[0].col};
    const Place at = args.keywordPlace();
    std::optional<Value> v = valueOf(*f, args, kw);
    if (!v) return;
    switch (f->key) {
      case Key::PosDir:
        d.posDir = glm::vec3(v->numbers);
        l.posRead = true;
        break;
      case Key::LightType:
        d.type = static_cast<LightType>(v->integer);
        break;
      case Key::Color:
        d.color = v->numbers;
        break;
      case Key::SpecularColor:
        d.specularColor = glm::vec3(v->numbers);
        break;
      case Key::Motion:
        d.motion = static_cast<Motion>(v->integer);
        l.motionGiven = true;
        l.motionPlace = at;
        break;
      case Key::Radius:
        d.radius = v->number();
        break;
      case Key::Speed:
        d.speed = v->number();
        break;
      case Key::SpotDirection:
        if (glm::vec3(v->numbers) == glm::vec3(0.0f))
          report_.error(at.line, at.col, at.length, "SPOT_DIRECTION is zero: expected a direction");
        d.spotDirection = glm::vec3(v->numbers);
        break;
      case Key::SpotAngle:
        if (!(v->numbers[0] >= 0 && v->numbers[0] <= v->numbers[1] && v->numbers[1] < 180))
          report_.error(at.line, at.col, at.length,
                        "SPOT_ANGLE inner, outer: expected 0 <= inner <= outer < 180 degrees");
        d.spotInner = v->numbers[0];
        d.spotOuter = v->numbers[1];
        break;
      case Key::Range:
        d.range = v->number();
        break;
      case Key::Shadow:
        d.shadow = v->integer == 1;
        break;
      case Key::ShadowSize:
        if ((v->integer & (v->integer - 1)) != 0) {
          report_.error(v->at.line, v->at.col, v->at.length,
                        kw + " " + v->written +
                            " is not a power of two from 64 to 4096: expected 64, 128, 256, 512, "
                            "1024, 2048 or 4096");
          break;
        }
        d.shadowSize = static_cast<int>(v->integer);
        break;
      case Key::ShadowSoftness:
        d.shadowSoftness = v->number();
        break;
      case Key::Object:
        d.object = v->id.id;
        break;
      default:
        break;  // the keys of other records
    }
  }

  // AMBIENTCOLOR / AMBIENTWEIGHT in #LIGHTS: the scene's ambient light.
  void ambientLine(const SmField& f, const std::string& kw, Args& args) {
    std::optional<Value> v = valueOf(f, args, kw);
    if (!v) return;
    if (f.key == Key::AmbientColor)
      sm_.ambientColor = glm::vec3(v->numbers);
    else
      sm_.ambientWeight = v->number();
  }

  void cameraLine(const std::string& kw, Args& args, const Line& line) {
    if (!cameraOpen_) {
      needRecord(line, "a camera");
      return;
    }
    const SmField* f = findSmKeyword(SmRecord::Camera, kw);
    if (!f) {
      unknown(args, "the camera", SmRecord::Camera);
      return;
    }
    CameraDesc& c = sm_.cameras.back();
    const Place at = args.keywordPlace();
    const Place valueAt = args.peek() ? args.placeOf(*args.peek()) : at;
    // Where each was given, even when malformed.
    if (f->key == Key::Position) c.positionPlace = at;
    if (f->key == Key::Target) c.targetPlace = at;
    if (f->key == Key::Up) c.upPlace = at;
    if (f->key == Key::Near) c.nearPlace = valueAt;
    if (f->key == Key::Far) c.farPlace = valueAt;
    std::optional<Value> v = valueOf(*f, args, kw);
    if (!v) return;
    switch (f->key) {
      case Key::Position:
        c.position = glm::vec3(v->numbers);
        break;
      case Key::Target:
        c.target = glm::vec3(v->numbers);
        break;
      case Key::Up:
        c.up = glm::vec3(v->numbers);
        break;
      case Key::Near:
        c.nearPlane = v->number();
        break;
      case Key::Far:
        c.farPlane = v->number();
        break;
      case Key::Fov:
        c.fovY = fieldOfView(*v, kw, at);
        break;
      case Key::Aspect:
        c.aspect = v->number();
        break;
      case Key::Speed:
        c.speed = v->number();
        break;
      case Key::TurnSpeed:
        c.rotationSpeed = v->number();
        break;
      default:
        break;  // the keys of other records
    }
  }

  // FOV in radians, or above pi in degrees (read as such, with a warning).
  float fieldOfView(const Value& v, const std::string& kw, const Place& at) {
    float fov = v.number();
    if (fov > 3.14159265f && fov < 180.0f) {
      report_.warning(at.line, at.col, at.length,
                      kw + " " + v.written + " is above pi: read as degrees (" +
                          // Rounded, not cut: 45 degrees is 0.7854 radians.
                          std::to_string(std::round(fov * 3.14159265f / 180.0f * 1e4f) / 1e4f)
                              .substr(0, 6) +
                          " radians)");
      fov = fov * 3.14159265f / 180.0f;
    }
    if (!(fov > 0 && fov < 3.14159265f))
      report_.error(v.at.line, v.at.col, v.at.length,
                    kw + " " + v.written +
                        " is out of range: expected a vertical field of view between 0 and pi "
                        "radians (or, above pi, below 180 degrees)");
    return fov;
  }

  void checkListCount(const std::optional<Count>& c, size_t found, const char* lines, int id) {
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
      checkListCount(o.cubes, d.cubeTextures.size() + o.badCubeLines, "CUBETEX", id);
    }
    checkListCount(o.textures, d.textures.size() + o.badTextureLines, "TEXTURE", id);
    checkListCount(o.lights, d.lights.size() + o.badLightLines, "LIGHT", id);
    checkListCount(o.parameters, static_cast<size_t>(o.parameterLines), "parameter", id);
    if (newId(sm_.objects, d.head,
              "duplicate object ID " + std::to_string(id) + " in " + header().spelled))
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
                        (!l.hasType  ? "TYPE line: expected TYPE DIRECTIONAL, POINT or SPOT"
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
      report_.warning(
          l.motionPlace.line, l.motionPlace.col, l.motionPlace.length,
          "directional light " + id +
              " has MOVING CIRCLE: a direction has no position to move; it stays fixed");
      d.motion = Motion::None;
    }
    if (newId(sm_.lights, d.head, "duplicate light ID " + id)) sm_.lights.push_back(std::move(d));
  }

  void endRecord() {
    if (object_) endObject();
    if (light_) endLight();
  }

  void endSection() override {
    endRecord();
    // "#CAMERA: 1" without an ID line: the section itself is its one camera.
    const long long found =
        section_ == Section::Camera && cameraOpen_ && !cameraHasId_ ? 1 : records();
    if (section_ != Section::Fog) {
      std::vector<int> ids;
      for (const LightDesc& l : sm_.lights) ids.push_back(l.head.id);
      checkCount(found, " ", section_ == Section::Lights ? " (IDs " + joinIds(ids) + ")" : "");
    }
    section_ = Section::None;
    cameraOpen_ = false;
    cameraHasId_ = false;
  }

  SmFile sm_;
  Section section_ = Section::None;
  Purpose purpose_ = Purpose::General;
  bool cameraOpen_ = false;
  bool cameraHasId_ = false;
  // The scene's fog came from FOG_* lines without a #FOG header.
  bool headerlessFog_ = false;
  std::optional<PendingObject> object_;
  std::optional<PendingLight> light_;
};

}  // namespace

SmFile parseSm(std::string_view text, std::string_view file, Diagnostics& out) {
  return SmParser(text, file, out).run();
}

}  // namespace phong
