#include "scene/scene_edits.h"

#include <cstdio>
#include <glm/trigonometric.hpp>
#include <string>

#include "formats/text.h"
#include "scene/paths.h"

namespace phong {
namespace {

// The shortest text for the radians `r` written in degrees that the loader reads back as `r`.
std::string degreesText(float r) {
  for (int digits = 1; digits < 9; ++digits) {
    char text[32];
    std::snprintf(text, sizeof text, "%.*g", digits, static_cast<double>(glm::degrees(r)));
    double read = 0;  // as the loader reads it
    if (parseDouble(text, read) == NumberStatus::Ok && glm::radians(static_cast<float>(read)) == r)
      return text;
  }
  return smNumber(glm::degrees(r));
}

class Edits {
 public:
  explicit Edits(std::vector<SmEdit>& out) : out_(out) {}

  // The record the next edits are about.
  void about(SmRecord record, int id, std::optional<Purpose> purpose = std::nullopt) {
    record_ = record;
    id_ = id;
    purpose_ = purpose;
  }

  SmEdit& add(const char* field, const std::string& value) {
    SmEdit e;
    e.record = record_;
    e.id = id_;
    e.field = field;
    e.value = value;
    e.purpose = purpose_;
    e.spelled = std::string(smRecordName(record_)) + "." +
                (record_ == SmRecord::Ambient ? "" : std::to_string(id_) + ".") + field + "=" +
                value;
    out_.push_back(std::move(e));
    return out_.back();
  }

  void number(const char* field, float before, float now) {
    if (before != now) add(field, smNumber(now));
  }

  // Components as the file has them where unchanged; with `degrees`, radians written in
  // degrees, an unchanged one kept as written (its text is not known).
  template <int N>
  SmEdit* vector(const char* field, const glm::vec<N, float>& before, const glm::vec<N, float>& now,
                 bool degrees = false) {
    if (before == now) return nullptr;
    std::string value;
    for (int k = 0; k < N; ++k) {
      const std::string c = !degrees                                ? smNumber(now[k])
                            : before[k] == now[k] && now[k] != 0.0f ? std::string("*")
                                                                    : degreesText(now[k]);
      value += (k ? ", " : "") + c;
    }
    return &add(field, value);
  }

 private:
  std::vector<SmEdit>& out_;
  SmRecord record_ = SmRecord::Object;
  int id_ = 0;
  std::optional<Purpose> purpose_;
};

void lightEdits(Edits& e, const Light& was, const Light& is) {
  e.about(SmRecord::Light, is.id);
  e.vector("POS/DIR", was.posDir, is.posDir);
  e.vector("COLOR", was.color, is.color);
  // Equal to the colour, it needs no line of its own; one that is written follows.
  if (SmEdit* s = e.vector("SPECULAR_COLOR", was.specularColor, is.specularColor))
    s->onlyWhereWritten = is.specularColor == is.color;
  e.number("RADIUS", was.radius, is.radius);
  e.number("SPEED", was.speed, is.speed);
  e.vector("SPOT_DIRECTION", was.spotDirection, is.spotDirection);
  e.vector("SPOT_ANGLE", glm::vec2(was.spotInner, was.spotOuter),
           glm::vec2(is.spotInner, is.spotOuter));
  if (was.range != is.range) {
    if (is.range > 0.0f)
      e.add("RANGE", smNumber(is.range));
    else
      e.add("RANGE", "").remove = true;  // no reach: infinite
  }
  // Off and the default size need no line.
  if (was.shadow != is.shadow) {
    if (is.shadow)
      e.add("SHADOW", "ON");
    else
      e.add("SHADOW", "").remove = true;
  }
  if (was.shadowSize != is.shadowSize) {
    if (is.shadowSize > 0)
      e.add("SHADOW_SIZE", std::to_string(is.shadowSize));
    else
      e.add("SHADOW_SIZE", "").remove = true;
  }
  e.number("SHADOW_SOFTNESS", was.shadowSoftness, is.shadowSoftness);
}

// CAST_SHADOW 0 or RECEIVE_SHADOW 0 where off; on, the default, needs no line.
void shadowSwitch(Edits& e, const char* field, bool was, bool is) {
  if (was == is) return;
  if (is)
    e.add(field, "").remove = true;
  else
    e.add(field, "0");
}

}  // namespace

SceneValues valuesOf(const Scene& scene) {
  return {scene.ambientColor, scene.ambientWeight, scene.lights, scene.objects};
}

void applyValues(Scene& scene, const SceneValues& values) {
  scene.ambientColor = values.ambientColor;
  scene.ambientWeight = values.ambientWeight;
  scene.lights = values.lights;
  scene.objects = values.objects;
}

std::vector<SmEdit> editsBetween(const SceneValues& saved, const SceneValues& now, bool degrees) {
  std::vector<SmEdit> out;
  Edits e(out);
  e.about(SmRecord::Ambient, 0);
  e.vector("COLOR", saved.ambientColor, now.ambientColor);
  e.number("WEIGHT", saved.ambientWeight, now.ambientWeight);
  for (size_t i = 0; i < saved.lights.size() && i < now.lights.size(); ++i)
    lightEdits(e, saved.lights[i], now.lights[i]);
  for (size_t i = 0; i < saved.objects.size() && i < now.objects.size(); ++i) {
    const Object &was = saved.objects[i], &is = now.objects[i];
    e.about(SmRecord::Object, is.head.id, is.head.purpose);
    e.vector("POSITION", was.position, is.position);
    e.vector("ROTATION", was.rotation, is.rotation, degrees);
    e.vector("SCALE", was.scale, is.scale);
    e.number("SPECULAR_POWER", was.specularPower, is.specularPower);
    e.number("REFLECTIVITY", was.reflectivity, is.reflectivity);
    e.number("REFRACTION_INDEX", was.refractionIndex, is.refractionIndex);
    e.number("FIRE_DMAX", was.fireDmax, is.fireDmax);
    e.number("TILING_FACTOR", was.tiling, is.tiling);
    shadowSwitch(e, "CAST_SHADOW", was.castShadow, is.castShadow);
    shadowSwitch(e, "RECEIVE_SHADOW", was.receiveShadow, is.receiveShadow);
  }
  return out;
}

SmWrite writeSmEdits(const std::filesystem::path& path, std::span<const SmEdit> edits,
                     Diagnostics& out) {
  auto failed = [&](const std::string& why) {
    Diagnostic d;
    d.file = path.string();
    d.message = why;
    out.add(std::move(d));
    return SmWrite::Failed;
  };
  std::string why;
  const std::optional<std::string> text = readFile(path, kMaxTextFile, why);
  if (!text) return failed("cannot read the scene file: " + why);
  const std::optional<std::string> edited = editSm(*text, path.string(), edits, out);
  if (!edited) return SmWrite::Failed;
  if (*edited == *text) return SmWrite::Unchanged;
  if (!replaceFile(path, *edited, why)) return failed(why);
  return SmWrite::Written;
}

void EditHistory::record(SceneValues before) {
  if (undo_.size() >= kMaxSteps) undo_.erase(undo_.begin());
  undo_.push_back(std::move(before));
  redo_.clear();
}

bool EditHistory::undo(SceneValues& current) {
  if (undo_.empty()) return false;
  redo_.push_back(std::move(current));
  current = std::move(undo_.back());
  undo_.pop_back();
  return true;
}

bool EditHistory::redo(SceneValues& current) {
  if (redo_.empty()) return false;
  undo_.push_back(std::move(current));
  current = std::move(redo_.back());
  redo_.pop_back();
  return true;
}

}  // namespace phong
