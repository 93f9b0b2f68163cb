#include "formats/sm.h"

#include <cmath>

#include "formats/sections.h"
#include "formats/sm_keywords.h"
#include "formats/text.h"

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

  // A line of one of an object's lists of IDs (TEXTURE 0): a malformed one, already reported,
  // still counts against the list's count.
  void idListLine(Args& args, std::vector<IdRef>& list, int& malformed) {
    if (auto id = idLine(args))
      list.push_back(*id);
    else
      ++malformed;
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

  // ON, OFF, 1 or 0 (any case) after `kw`; `what` lists them for the message.
  std::optional<bool> switchLine(Args& args, const std::string& kw, const char* what) {
    const Token* t = args.peek();
    std::optional<std::string_view> w = args.word(what);
    if (!w || !args.end()) return std::nullopt;
    if (std::optional<int> on = smWordValue(SmValue::Switch, *t)) return *on == 1;
    const Place at = args.placeOf(*t);
    report_.error(
        at.line, at.col, at.length,
        "expected " + std::string(what) + " after " + kw + ", found '" + std::string(*w) + "'");
    return std::nullopt;
  }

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
        std::optional<float> v = numberLine(args, "the parameter's value");
        if (!v) return;
        report_.warning(at.line, at.col, at.length,
                        "unknown specific parameter '" + std::string(args.keyword().text) +
                            "' (known: " + parameterNames() + "): kept, but nothing reads it");
        d.parameters[kw] = *v;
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
    switch (f->key) {
      case Key::Model:
        o.modelLine = true;
        if (auto id = idLine(args)) d.model = id;
        break;
      case Key::TextureCount:
        o.textures = count(args, kw);
        break;
      case Key::Texture:
        idListLine(args, d.textures, o.badTextureLines);
        break;
      case Key::CubeCount:
        o.cubes = count(args, kw);
        break;
      case Key::Cube:
        idListLine(args, d.cubeTextures, o.badCubeLines);
        break;
      case Key::Shader:
        o.shaderLine = true;
        if (auto id = idLine(args)) d.shader = id;
        break;
      case Key::LightCount:
        o.lights = count(args, kw);
        break;
      case Key::Light:
        idListLine(args, d.lights, o.badLightLines);
        break;
      case Key::ParameterCount:
        o.parameters = count(args, kw);
        if (o.parameters) o.parameterLinesLeft = o.parameters->value;
        break;
      case Key::SpecularPower:
      case Key::Reflectivity:
      case Key::RefractionIndex:
      case Key::FireDmax:
      case Key::HeightScale: {
        ++o.parameterLines;
        const Token* t = args.peek();
        if (auto v = numberLine(args, "a value")) {
          if (f->key == Key::SpecularPower && *v <= 0) {
            const Place at = args.placeOf(*t);
            report_.error(at.line, at.col, at.length,
                          "SPECULAR_POWER " + std::string(t->text) +
                              " is out of range: expected a shininess exponent greater than 0");
          }
          d.parameters[f->name] = *v;
        }
        break;
      }
      case Key::AmbientWeight: {
        const Token* t = args.peek();
        if (auto w = numberLine(args, "a weight")) {
          const Place at = args.placeOf(*t);
          if (*w < 0 || *w > 1)
            report_.error(at.line, at.col, at.length,
                          "AMBIENT_WEIGHT " + std::string(t->text) +
                              " is out of range: expected a weight from 0 to 1");
          d.ambientWeight = *w;
        }
        break;
      }
      case Key::Position:
        if (auto v = vec3Line(args, "x, y, z")) d.position = *v;
        break;
      case Key::Rotation:
        d.rotationPlace = args.keywordPlace();
        if (auto v = vec3Line(args, "x, y, z angles")) d.rotation = *v;
        break;
      case Key::Scale:
        if (auto v = vec3Line(args, "x, y, z")) d.scale = *v;
        break;
      case Key::Tiling:
        if (auto v = numberLine(args, "a tiling factor")) d.tiling = *v;
        break;
      case Key::Label:
        if (line.tokens.size() < 2)
          args.missing("a word");
        else
          d.type = std::string(line.span(1, line.tokens.size() - 1));
        break;
      case Key::HeightMap:
        if (auto id = idLine(args)) d.heightMap = id;
        break;
      case Key::Visible: {
        Place at = args.keywordPlace();
        std::optional<long long> v = args.integer("0 or 1");
        if (v && args.end()) {
          if (*v != 0 && *v != 1)
            report_.error(at.line, at.col, at.length,
                          "expected 0 or 1 after VISIBLE, found " + std::to_string(*v));
          d.visible = *v == 1;
        }
        break;
      }
      case Key::CastShadow:
        if (auto on = switchLine(args, kw, "0 or 1 (or OFF, ON)")) d.castShadow = *on;
        break;
      case Key::ReceiveShadow:
        if (auto on = switchLine(args, kw, "0 or 1 (or OFF, ON)")) d.receiveShadow = *on;
        break;
      case Key::FogColor:
      case Key::FogStart:
      case Key::FogRange:
        if (!d.fog) {
          d.fog = FogDesc{};
          d.fog->place = args.keywordPlace();
        }
        fogLine(*f, kw, args, *d.fog);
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
    if (f.key == Key::FogColor) {
      if (auto c = colorLine(args)) fog.color = *c;
    } else if (f.key == Key::FogStart) {
      if (auto v = numberLine(args, "a distance")) fog.start = *v;
    } else {
      Place at = args.keywordPlace();
      if (auto v = numberLine(args, "a distance")) {
        if (*v <= 0)
          report_.error(at.line, at.col, at.length,
                        kw + " must be greater than 0 (the distance over which fog thickens)");
        fog.range = *v;
      }
    }
  }

  void lightLine(const std::string& kw, Args& args, const Line& line) {
    if (const SmField* ambient = findSmKeyword(SmRecord::Ambient, kw)) {
      ambientLine(*ambient, args);
      return;
    }
    const SmField* f = findSmKeyword(SmRecord::Light, kw);
    if (f && f->key == Key::LightsCount) {
      if (auto c = count(args, kw)) {
        if (header().count && *header().count != c->value) {
          report_.error(c->place.line, c->place.col, c->place.length,
                        kw + " " + std::to_string(c->value) +
                            " disagrees with the header's count " +
                            std::to_string(*header().count));
        }
        recount(c->value, c->place, std::string(line.tokens[0].text));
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
    switch (f->key) {
      case Key::PosDir:
        l.hasPos = true;
        l.posPlace = {line.number, line.tokens[0].col, line.endCol() - line.tokens[0].col};
        if (auto v = vec3Line(args, "x, y, z")) {
          d.posDir = *v;
          l.posRead = true;
        }
        break;
      case Key::LightType: {
        l.hasType = true;
        const Token* t = args.peek();
        const std::string types = smWordList(SmValue::LightType);
        std::optional<std::string_view> w = args.word(("a light type (" + types + ")").c_str());
        if (!w || !args.end()) return;
        if (std::optional<int> type = smWordValue(SmValue::LightType, *t)) {
          d.type = static_cast<LightType>(*type);
        } else {
          Place at = args.placeOf(*t);
          report_.error(
              at.line, at.col, at.length,
              "unknown light type '" + std::string(*w) + "': expected " + types + " (or 0, 1, 2)");
        }
        break;
      }
      case Key::Color:
        l.hasColor = true;
        if (auto c = colorLine(args)) d.color = *c;
        break;
      case Key::SpecularColor:
        if (auto c = colorLine(args)) d.specularColor = glm::vec3(*c);
        break;
      case Key::Motion: {
        const Token* t = args.peek();
        const std::string motions = smWordList(SmValue::Motion);
        std::optional<std::string_view> w = args.word(("a motion (" + motions + ")").c_str());
        if (!w || !args.end()) return;
        if (std::optional<int> motion = smWordValue(SmValue::Motion, *t)) {
          d.motion = static_cast<Motion>(*motion);
        } else {
          Place at = args.placeOf(*t);
          report_.error(
              at.line, at.col, at.length,
              "unknown motion '" + std::string(*w) + "': expected " + motions + " (or 0, 1)");
          return;
        }
        l.motionGiven = true;
        l.motionPlace = args.keywordPlace();
        break;
      }
      case Key::Radius:
        if (auto v = numberLine(args, "a radius")) d.radius = *v;
        break;
      case Key::Speed:
        if (auto v = numberLine(args, "a speed in degrees per second")) d.speed = *v;
        break;
      case Key::SpotDirection: {
        Place at = args.keywordPlace();
        if (auto v = vec3Line(args, "x, y, z")) {
          if (*v == glm::vec3(0.0f))
            report_.error(at.line, at.col, at.length,
                          "SPOT_DIRECTION is zero: expected a direction");
          d.spotDirection = *v;
        }
        break;
      }
      case Key::SpotAngle: {
        Place at = args.keywordPlace();
        std::optional<glm::vec4> v = args.vector(2, 2, "inner, outer angles in degrees");
        if (!v || !args.end()) return;
        if (!((*v)[0] >= 0 && (*v)[0] <= (*v)[1] && (*v)[1] < 180))
          report_.error(at.line, at.col, at.length,
                        "SPOT_ANGLE inner, outer: expected 0 <= inner <= outer < 180 degrees");
        d.spotInner = (*v)[0];
        d.spotOuter = (*v)[1];
        break;
      }
      case Key::Range: {
        Place at = args.keywordPlace();
        if (auto v = numberLine(args, "a distance")) {
          if (*v <= 0) report_.error(at.line, at.col, at.length, "RANGE must be greater than 0");
          d.range = *v;
        }
        break;
      }
      case Key::Shadow:
        if (auto on = switchLine(args, kw, "ON or OFF (or 1, 0)")) d.shadow = *on;
        break;
      case Key::ShadowSize: {
        const Token* t = args.peek();
        std::optional<long long> n = args.integer("a power of two from 64 to 4096");
        if (!n || !args.end()) break;
        if (*n < 64 || *n > 4096 || (*n & (*n - 1)) != 0) {
          const Place at = args.placeOf(*t);
          report_.error(at.line, at.col, at.length,
                        kw + " " + std::string(t->text) +
                            " is not a power of two from 64 to 4096: expected 64, 128, 256, 512, "
                            "1024, 2048 or 4096");
          break;
        }
        d.shadowSize = static_cast<int>(*n);
        break;
      }
      case Key::ShadowSoftness: {
        const Token* t = args.peek();
        if (auto r = numberLine(args, "a radius in texels")) {
          const Place at = args.placeOf(*t);
          if (!(*r >= 0 && *r <= 8))
            report_.error(at.line, at.col, at.length,
                          kw + " " + std::string(t->text) +
                              " is out of range: expected a radius in texels from 0 to 8");
          d.shadowSoftness = *r;
        }
        break;
      }
      case Key::Object:
        if (auto id = idLine(args)) d.object = id->id;
        break;
      default:
        break;  // the keys of other records
    }
  }

  // AMBIENTCOLOR / AMBIENTWEIGHT in #LIGHTS: the scene's ambient light.
  void ambientLine(const SmField& f, Args& args) {
    if (f.key == Key::AmbientColor) {
      if (auto c = colorLine(args)) sm_.ambientColor = glm::vec3(*c);
      return;
    }
    const Token* t = args.peek();
    if (auto w = numberLine(args, "a weight")) {
      const Place at = args.placeOf(*t);
      if (*w < 0 || *w > 1)
        report_.error(at.line, at.col, at.length,
                      "AMBIENTWEIGHT " + std::string(t->text) +
                          " is out of range: expected a weight from 0 to 1");
      sm_.ambientWeight = *w;
    }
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
    switch (f->key) {
      case Key::Position:
        c.positionPlace = at;
        if (auto v = vec3Line(args, "x, y, z")) c.position = *v;
        break;
      case Key::Target:
        c.targetPlace = at;
        if (auto v = vec3Line(args, "x, y, z")) c.target = *v;
        break;
      case Key::Up:
        c.upPlace = at;
        if (auto v = vec3Line(args, "x, y, z")) c.up = *v;
        break;
      case Key::Near:
        c.nearPlace = valueAt;
        positive("a distance", c.nearPlane);
        break;
      case Key::Far:
        c.farPlace = valueAt;
        positive("a distance", c.farPlane);
        break;
      case Key::Fov:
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
                          written +
                              " is out of range: expected a vertical field of view between 0 "
                              "and pi radians (or, above pi, below 180 degrees)");
          c.fovY = fov;
        }
        break;
      case Key::Aspect: {
        float a = 0;
        positive("a width / height ratio", a);
        c.aspect = a;
        break;
      }
      case Key::Speed:
        positive("a speed", c.speed);
        break;
      case Key::TurnSpeed:
        positive("a turning speed", c.rotationSpeed);
        break;
      default:
        break;  // the keys of other records
    }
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
