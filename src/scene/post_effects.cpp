#include "scene/post_effects.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

namespace phong {

namespace {

bool sameWord(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

std::optional<int> wholeNumber(std::string_view s) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

}  // namespace

std::optional<size_t> findEffect(std::span<const PostEffect> effects, std::string_view nameOrId) {
  const bool engineOnly = nameOrId.size() > kEnginePrefix.size() &&
                          sameWord(nameOrId.substr(0, kEnginePrefix.size()), kEnginePrefix);
  if (engineOnly) nameOrId.remove_prefix(kEnginePrefix.size());
  if (nameOrId.empty()) return std::nullopt;
  const std::optional<int> id = wholeNumber(nameOrId);
  for (bool engine : {false, true})
    for (size_t i = 0; i < effects.size(); ++i) {
      const PostEffect& e = effects[i];
      if (e.engine != engine || (engineOnly && !engine)) continue;
      if ((id && !engine && e.id == *id) || sameWord(e.name, nameOrId)) return i;
    }
  return std::nullopt;
}

std::string effectList(std::span<const PostEffect> effects) {
  std::string out;
  for (const PostEffect& e : effects) {
    out += out.empty() ? "" : ", ";
    if (!e.engine) {
      out += (e.name.empty() ? "?" : e.name) + " (ID " + std::to_string(e.id) + ")";
      continue;
    }
    // An EM.txt effect of the same name hides it from the plain name.
    const bool hidden = std::any_of(effects.begin(), effects.end(), [&](const PostEffect& o) {
      return !o.engine && sameWord(o.name, e.name);
    });
    out += (hidden ? std::string(kEnginePrefix) : std::string()) + e.name;
  }
  return out.empty() ? "none" : out;
}

std::optional<size_t> effectInputPosition(UniformRole role, int index,
                                          const std::array<PassInput, kPassInputs>& inputs) {
  auto first = [&](InputKind kind) -> std::optional<size_t> {
    for (size_t i = 0; i < inputs.size(); ++i)
      if (inputs[i].kind == kind) return i;
    return std::nullopt;
  };
  switch (role) {
    case UniformRole::EffectInput:
      if (index < 0 || static_cast<size_t>(index) >= inputs.size() ||
          inputs[static_cast<size_t>(index)].kind == InputKind::None)
        return std::nullopt;
      return static_cast<size_t>(index);
    case UniformRole::EffectColor:
      return first(InputKind::Colour);
    case UniformRole::EffectDepth:
      return first(InputKind::Depth);
    case UniformRole::EffectBlur:
      for (size_t i = inputs.size(); i-- > 0;)
        if (inputs[i].kind == InputKind::Colour) return i;
      return std::nullopt;
    default:
      return std::nullopt;
  }
}

EffectUniforms effectUniforms(const EffectPass& pass, const EffectFrame& frame) {
  EffectUniforms u;
  const float w = static_cast<float>(std::max(frame.width, 1));
  const float h = static_cast<float>(std::max(frame.height, 1));
  const float k = pass.data.empty() ? 0.0f : pass.data[0];
  const float diagonal = std::sqrt(2.0f) / 2.0f;
  u.step = k * glm::vec4(1.0f / w, 1.0f / h, diagonal / w, diagonal / h);
  u.data = pass.data;
  u.resolution = {w, h, 1.0f / w, 1.0f / h};
  if (pass.data.size() >= 5) {
    u.nearPlane = pass.data[1];
    u.farPlane = pass.data[2];
    u.fade = pass.data[3];
    u.clarity = pass.data[4];
  } else {
    u.nearPlane = frame.nearPlane;
    u.farPlane = frame.farPlane;
    u.clarity = frame.focus;
    u.fade = std::max(frame.focus * 0.5f, frame.nearPlane);
  }
  return u;
}

}  // namespace phong
