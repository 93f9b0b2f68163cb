// Post effects (scene/post_effects, gpu/post_effects): where a pass's samplers read, a pass's
// values, choosing an effect, effect shaders bound by meaning; then every effect of both corpus
// EM.txt files and the engine's, drawn over a 64x48 frame of scenes/tarea10, against a CPU model
// of each pass's maths over that frame: bilinear CLAMP_TO_EDGE sampling (depth NEAREST, read
// back through a pass), each fragment at its centre, a byte per channel kept between passes.
// Every pixel within 2/255 per channel, but for omyto's DOF (four passes, each dividing by a
// depth-weighted total): every pixel within 3/255 and 99% within 2/255; Nhan's five sub-texel
// blurs are checked pass by pass. Then passes that ping-pong between FBOs in any order, targets
// made once per size, and an effect drawn into a run of frames.
#include "gpu/post_effects.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "gpu/context.h"
#include "gpu/gl.h"
#include "gpu/pixels.h"
#include "gpu/program.h"
#include "gpu/renderer.h"
#include "probe.h"
#include "scene/post_effects.h"
#include "scene/shader_binding.h"
#include "support.h"

namespace fs = std::filesystem;

namespace phong {
namespace {

using test::PixelTally;

constexpr float kTolerance = 2.0f;  // of 255, per channel
constexpr int kW = 64, kH = 48;

const char* const kNhan = "Nhan1989__SimpleOpenGLESFramework";
const char* const kOmyto = "omyto__tbod";

fs::path corpusEm(const char* entry) {
  return fs::path(PHONG_CORPUS_DIR) / entry / "Resources" / "EM.txt";
}
fs::path defaultScene() { return fs::path(PHONG_SOURCE_DIR) / "scenes/tarea10/SM.txt"; }

PassInput colour(int n) { return {InputKind::Colour, n, {}}; }
PassInput depth(int n) { return {InputKind::Depth, n, {}}; }
const PassInput kNone{};

// ---- Pure: input positions, a pass's values, choosing an effect ---------------------------

TEST(PostEffectsPure, SamplersReadTheInputTheirMeaningNames) {
  using P = std::optional<size_t>;
  const P no;
  struct Case {
    const char* layout;
    std::array<PassInput, kPassInputs> inputs;
    P input0, input1, input2, colour, depth, blur;
  };
  const Case cases[] = {
      {"1c, 0, 0", {colour(1), kNone, kNone}, 0, no, no, 0, no, 0},
      {"1d, 1c, 0", {depth(1), colour(1), kNone}, 0, 1, no, 1, 0, 1},
      {"1c, 1d, 2c", {colour(1), depth(1), colour(2)}, 0, 1, 2, 0, 1, 2},
      {"0, 0, 0", {kNone, kNone, kNone}, no, no, no, no, no, no},
      {"1c, 3c, 0", {colour(1), colour(3), kNone}, 0, 1, no, 0, no, 1},
      {"0, 2c, 1d", {kNone, colour(2), depth(1)}, no, 1, 2, 1, 2, 1},
      {"2d, 0, 3d", {depth(2), kNone, depth(3)}, 0, no, 2, no, 0, no},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.layout);
    EXPECT_EQ(effectInputPosition(UniformRole::EffectInput, 0, c.inputs), c.input0);
    EXPECT_EQ(effectInputPosition(UniformRole::EffectInput, 1, c.inputs), c.input1);
    EXPECT_EQ(effectInputPosition(UniformRole::EffectInput, 2, c.inputs), c.input2);
    EXPECT_EQ(effectInputPosition(UniformRole::EffectInput, 3, c.inputs), no) << "past the three";
    EXPECT_EQ(effectInputPosition(UniformRole::EffectInput, -1, c.inputs), no);
    EXPECT_EQ(effectInputPosition(UniformRole::EffectColor, 0, c.inputs), c.colour);
    EXPECT_EQ(effectInputPosition(UniformRole::EffectDepth, 0, c.inputs), c.depth);
    EXPECT_EQ(effectInputPosition(UniformRole::EffectBlur, 0, c.inputs), c.blur);
    EXPECT_EQ(effectInputPosition(UniformRole::Texture, 0, c.inputs), no) << "not an input";
  }
}

TEST(PostEffectsPure, StepIsKTimesATexelAndItsDiagonal) {
  const float diagonal = std::sqrt(2.0f) / 2.0f;
  for (float k : {1.0f, 5.0f, 43.0f, 0.0f}) {
    EffectPass pass;
    pass.data = {k};
    for (auto [w, h] : {std::pair{64, 48}, std::pair{960, 720}, std::pair{7, 3}}) {
      SCOPED_TRACE("k " + std::to_string(k) + " at " + std::to_string(w) + "x" + std::to_string(h));
      const EffectUniforms u = effectUniforms(pass, {w, h, 0.1f, 500.0f, 10.0f});
      EXPECT_FLOAT_EQ(u.step.x, k / static_cast<float>(w));
      EXPECT_FLOAT_EQ(u.step.y, k / static_cast<float>(h));
      EXPECT_FLOAT_EQ(u.step.z, k * diagonal / static_cast<float>(w));
      EXPECT_FLOAT_EQ(u.step.w, k * diagonal / static_cast<float>(h));
      EXPECT_FLOAT_EQ(u.resolution.x, static_cast<float>(w));
      EXPECT_FLOAT_EQ(u.resolution.y, static_cast<float>(h));
      EXPECT_FLOAT_EQ(u.resolution.z, 1.0f / static_cast<float>(w));
      EXPECT_FLOAT_EQ(u.resolution.w, 1.0f / static_cast<float>(h));
      EXPECT_EQ(u.data, pass.data);
    }
  }
  const EffectUniforms none = effectUniforms(EffectPass{}, {64, 48, 0.1f, 500.0f, 10.0f});
  EXPECT_EQ(none.step, glm::vec4(0.0f)) << "no OtherData: no step";
}

TEST(PostEffectsPure, FiveNumbersGiveDepthOfFieldsValuesElseTheCameras) {
  const EffectFrame frame{64, 48, 0.5f, 80.0f, 12.0f};
  EffectPass five;
  five.data = {9.0f, 0.1f, 500.0f, 15.0f, 5.0f};
  const EffectUniforms a = effectUniforms(five, frame);
  EXPECT_FLOAT_EQ(a.nearPlane, 0.1f);
  EXPECT_FLOAT_EQ(a.farPlane, 500.0f);
  EXPECT_FLOAT_EQ(a.fade, 15.0f);
  EXPECT_FLOAT_EQ(a.clarity, 5.0f);
  EXPECT_FLOAT_EQ(a.step.x, 9.0f / 64.0f) << "the step is still OtherData[0]";
  for (std::vector<float> data : {std::vector<float>{}, {1.0f}, {1.0f, 2.0f, 3.0f, 4.0f}}) {
    SCOPED_TRACE(std::to_string(data.size()) + " numbers");
    EffectPass fewer;
    fewer.data = data;
    const EffectUniforms b = effectUniforms(fewer, frame);
    EXPECT_FLOAT_EQ(b.nearPlane, 0.5f);
    EXPECT_FLOAT_EQ(b.farPlane, 80.0f);
    EXPECT_FLOAT_EQ(b.clarity, 12.0f) << "the camera's focus distance";
    EXPECT_FLOAT_EQ(b.fade, 6.0f) << "half of it";
  }
}

TEST(PostEffectsPure, AnEffectIsFoundByIdOrNameInAnyCase) {
  auto effect = [](int id, const char* name, bool engine) {
    PostEffect e;
    e.id = id;
    e.name = name;
    e.engine = engine;
    return e;
  };
  const std::vector<PostEffect> effects = {
      effect(0, "BW", false), effect(3, "Bloom", false), effect(1, "DOF", false),
      effect(4, "bw", true),  effect(5, "blur", true),   effect(6, "bloom", true),
      effect(7, "dof", true),
  };
  struct Case {
    const char* asked;
    std::optional<size_t> found;
  };
  const Case cases[] = {
      {"0", 0},
      {"3", 1},
      {"1", 2},
      {"bw", 0},
      {"Bw", 0},
      {"BLOOM", 1},
      {"bloom", 1},
      {"dOf", 2},
      {"blur", 4},
      {"BLUR", 4},
      {"2", std::nullopt},
      {"5", std::nullopt},
      {"sharpen", std::nullopt},
      {"03x", std::nullopt},
      {"bw ", std::nullopt},
  };
  for (const Case& c : cases)
    EXPECT_EQ(findEffect(effects, c.asked), c.found)
        << "'" << c.asked << "': a file's effect by ID or name, then the engine's by name";
  // Without a file's effects, the engine's names find the engine's.
  const std::vector<PostEffect> engine(effects.begin() + 3, effects.end());
  EXPECT_EQ(findEffect(engine, "bw"), 0u);
  EXPECT_EQ(findEffect(engine, "BLOOM"), 2u);
  EXPECT_EQ(findEffect(engine, "DOF"), 3u);
  EXPECT_EQ(findEffect(engine, "4"), std::nullopt) << "the engine's effects have no ID to ask";
  EXPECT_EQ(findEffect({}, "bw"), std::nullopt);
}

// ---- Pure: effect shaders' inputs by meaning ---------------------------------------------

ShaderInput input(const char* name, InputType type, int declared, int size = 1) {
  return {name, type, size, declared};
}

ShaderBindings bind(const std::vector<ShaderInput>& uniforms, ShaderKind kind) {
  return bindShaderInputs(uniforms, {}, {}, kind);
}

const UniformBinding& binding(const ShaderBindings& b, const std::string& name) {
  for (const UniformBinding& u : b.uniforms)
    if (u.input.name == name) return u;
  ADD_FAILURE() << "no binding of " << name;
  static const UniformBinding none;
  return none;
}

// "INPUT 2 (by words)": what a test message shows.
std::string said(const UniformBinding& b) {
  return meaningName(b.role, b.index) + " (" + ruleName(b.rule) + ")" +
         (b.why.empty() ? "" : ": " + b.why);
}

void expectBound(const ShaderBindings& b, const std::string& name, UniformRole role, int index,
                 BindRule rule) {
  const UniformBinding& u = binding(b, name);
  EXPECT_EQ(u.role, role) << name << " is " << said(u);
  EXPECT_EQ(u.index, index) << name << " is " << said(u);
  EXPECT_EQ(u.rule, rule) << name << " is " << said(u);
}

TEST(PostEffectsBinding, NumberedSamplersAreThePassInputs) {
  const auto S = InputType::Sampler2D;
  // Declared out of order: the numbers say which input, not the order.
  const ShaderBindings zero =
      bind({input("u_texture2", S, 0), input("u_texture0", S, 1), input("u_texture1", S, 2)},
           ShaderKind::Effect);
  expectBound(zero, "u_texture0", UniformRole::EffectInput, 0, BindRule::Exact);
  expectBound(zero, "u_texture1", UniformRole::EffectInput, 1, BindRule::Exact);
  expectBound(zero, "u_texture2", UniformRole::EffectInput, 2, BindRule::Exact);

  const ShaderBindings fromZero =
      bind({input("u_map0", S, 0), input("u_map1", S, 1)}, ShaderKind::Effect);
  expectBound(fromZero, "u_map0", UniformRole::EffectInput, 0, BindRule::Words);
  expectBound(fromZero, "u_map1", UniformRole::EffectInput, 1, BindRule::Words);

  const ShaderBindings fromOne = bind(
      {input("u_map1", S, 0), input("u_map2", S, 1), input("u_map3", S, 2)}, ShaderKind::Effect);
  expectBound(fromOne, "u_map1", UniformRole::EffectInput, 0, BindRule::Words);
  expectBound(fromOne, "u_map2", UniformRole::EffectInput, 1, BindRule::Words);
  expectBound(fromOne, "u_map3", UniformRole::EffectInput, 2, BindRule::Words);
  EXPECT_NE(binding(fromOne, "u_map1").why.find("numbered from 1"), std::string::npos);

  // A 1..n run beside an input 0 named outright counts from 0.
  const ShaderBindings mixed =
      bind({input("u_texture0", S, 0), input("u_extra1", S, 1)}, ShaderKind::Effect);
  expectBound(mixed, "u_extra1", UniformRole::EffectInput, 1, BindRule::Words);
}

TEST(PostEffectsBinding, ASamplerArrayTakesTheInputsFromTheFirstFree) {
  const auto S = InputType::Sampler2D;
  const ShaderBindings alone = bind({input("u_inputs", S, 0, 3)}, ShaderKind::Effect);
  expectBound(alone, "u_inputs", UniformRole::EffectInput, 0, BindRule::Order);
  const ShaderBindings after =
      bind({input("u_texture0", S, 0), input("u_rest", S, 1, 2)}, ShaderKind::Effect);
  expectBound(after, "u_rest", UniformRole::EffectInput, 1, BindRule::Order);
  // And what it takes is taken: a sampler naming nothing after it gets the input after those.
  const ShaderBindings then =
      bind({input("u_rest", S, 0, 2), input("u_other", S, 1)}, ShaderKind::Effect);
  expectBound(then, "u_other", UniformRole::EffectInput, 2, BindRule::Order);
}

TEST(PostEffectsBinding, DefinedAliasesBindByTheNameGlReports) {
  // omyto's FSDOF.glsl: `#define u_depthTexture u_texture1`; GL reports u_texture0..2 only, so
  // the numbers decide, not the alias's words (u_depthTexture alone would read INPUT_DEPTH).
  const auto S = InputType::Sampler2D;
  const ShaderBindings b =
      bind({input("u_texture0", S, 0), input("u_texture1", S, 1), input("u_texture2", S, 2)},
           ShaderKind::Effect);
  for (const UniformBinding& u : b.uniforms) EXPECT_EQ(u.role, UniformRole::EffectInput);
  // FSDOFBlur.glsl: depth at unit 0, the picture at unit 1: still by number.
  const ShaderBindings blur =
      bind({input("u_texture0", S, 0), input("u_texture1", S, 1)}, ShaderKind::Effect);
  expectBound(blur, "u_texture0", UniformRole::EffectInput, 0, BindRule::Exact);
  expectBound(blur, "u_texture1", UniformRole::EffectInput, 1, BindRule::Exact);
}

TEST(PostEffectsBinding, NamesThatSayColourDepthOrBlurReadThoseInputs) {
  const auto S = InputType::Sampler2D;
  const ShaderBindings b = bind({input("u_blurred", S, 0), input("u_depthMap", S, 1),
                                 input("u_colorTexture", S, 2), input("sceneImage", S, 3)},
                                ShaderKind::Effect);
  expectBound(b, "u_colorTexture", UniformRole::EffectColor, 0, BindRule::Words);
  expectBound(b, "u_depthMap", UniformRole::EffectDepth, 0, BindRule::Words);
  expectBound(b, "u_blurred", UniformRole::EffectBlur, 0, BindRule::Words);
  expectBound(b, "sceneImage", UniformRole::EffectColor, 0, BindRule::Words);
  // Over depth of field's 1c, 1d, 2c they read units 0, 1 and 2.
  const std::array<PassInput, kPassInputs> dof{colour(1), depth(1), colour(2)};
  EXPECT_EQ(effectInputPosition(binding(b, "u_colorTexture").role, 0, dof), 0u);
  EXPECT_EQ(effectInputPosition(binding(b, "u_depthMap").role, 0, dof), 1u);
  EXPECT_EQ(effectInputPosition(binding(b, "u_blurred").role, 0, dof), 2u);
  // A sampler naming nothing takes the first input no number claims.
  const ShaderBindings rest =
      bind({input("u_texture0", S, 0), input("u_sampler", S, 1)}, ShaderKind::Effect);
  expectBound(rest, "u_sampler", UniformRole::EffectInput, 1, BindRule::Order);
}

TEST(PostEffectsBinding, AnEffectsValuesBindExactlyAndObjectsValuesStayUnset) {
  const auto F = InputType::Float, V4 = InputType::Vec4;
  const ShaderBindings b =
      bind({input("u_step", V4, 0), input("u_limit", F, 1), input("u_mix", F, 2),
            input("u_threshold", F, 3), input("u_near", F, 4), input("u_far", F, 5),
            input("u_fade", F, 6), input("u_clarity", F, 7), input("u_resolution", V4, 8),
            input("u_WVP", InputType::Mat4, 9), input("u_offset", F, 10), input("u_time", F, 11),
            input("u_focusDistance", F, 12)},
           ShaderKind::Effect);
  expectBound(b, "u_step", UniformRole::EffectStep, 0, BindRule::Exact);
  expectBound(b, "u_limit", UniformRole::EffectData, 0, BindRule::Exact);
  expectBound(b, "u_mix", UniformRole::EffectData, 0, BindRule::Exact);
  expectBound(b, "u_threshold", UniformRole::EffectData, 0, BindRule::Exact);
  expectBound(b, "u_near", UniformRole::EffectNear, 0, BindRule::Exact);
  expectBound(b, "u_far", UniformRole::EffectFar, 0, BindRule::Exact);
  expectBound(b, "u_fade", UniformRole::EffectFade, 0, BindRule::Exact);
  expectBound(b, "u_clarity", UniformRole::EffectClarity, 0, BindRule::Exact);
  expectBound(b, "u_resolution", UniformRole::EffectResolution, 0, BindRule::Exact);
  // Nhan's FSPreBloom.glsl names its threshold u_offset.
  expectBound(b, "u_offset", UniformRole::EffectData, 0, BindRule::Words);
  expectBound(b, "u_focusDistance", UniformRole::EffectClarity, 0, BindRule::Words);
  expectBound(b, "u_time", UniformRole::Time, 0, BindRule::Exact);
  const UniformBinding& wvp = binding(b, "u_WVP");
  EXPECT_EQ(wvp.role, UniformRole::Unknown) << "an effect pass draws no object: " << said(wvp);
  EXPECT_EQ(wvp.rule, BindRule::Unset);
  EXPECT_NE(wvp.why.find("draws no object"), std::string::npos) << wvp.why;
}

TEST(PostEffectsBinding, ASceneShaderTakesNoEffectMeaning) {
  const auto F = InputType::Float, V4 = InputType::Vec4;
  const ShaderBindings b = bind({input("u_step", V4, 0), input("u_near", F, 1),
                                 input("u_limit", F, 2), input("u_clarity", F, 3)},
                                ShaderKind::Scene);
  for (const UniformBinding& u : b.uniforms) {
    EXPECT_FALSE(isEffectMeaning(u.role)) << u.input.name << " is " << said(u);
    EXPECT_EQ(u.rule, BindRule::Unset) << u.input.name << " is " << said(u);
  }
  // And its samplers are the object's textures, not a pass's inputs.
  const ShaderBindings s = bind(
      {input("u_texture0", InputType::Sampler2D, 0), input("u_depthMap", InputType::Sampler2D, 1)},
      ShaderKind::Scene);
  expectBound(s, "u_texture0", UniformRole::Texture, 0, BindRule::Exact);
  EXPECT_FALSE(isEffectMeaning(binding(s, "u_depthMap").role));
}

// ---- The CPU model --------------------------------------------------------------------------

// A frame or target as floats 0..1, row 0 the bottom (as GL samples it).
struct Frame {
  int w = 0, h = 0;
  std::vector<glm::vec4> px;
  const glm::vec4& texel(int x, int y) const {  // CLAMP_TO_EDGE
    x = std::clamp(x, 0, w - 1);
    y = std::clamp(y, 0, h - 1);
    return px[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)];
  }
};

Frame fromPixels(const Pixels& p) {
  Frame f{p.width, p.height, {}};
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      const uint8_t* c = p.at(x, p.height - 1 - y);
      f.px.push_back(glm::vec4(c[0], c[1], c[2], c[3]) / 255.0f);
    }
  return f;
}

// GL_LINEAR with CLAMP_TO_EDGE.
glm::vec4 linear(const Frame& t, glm::vec2 uv) {
  const float x = uv.x * static_cast<float>(t.w) - 0.5f, y = uv.y * static_cast<float>(t.h) - 0.5f;
  const float x0 = std::floor(x), y0 = std::floor(y);
  const float fx = x - x0, fy = y - y0;
  const int i = static_cast<int>(x0), j = static_cast<int>(y0);
  const glm::vec4 bottom = glm::mix(t.texel(i, j), t.texel(i + 1, j), fx);
  const glm::vec4 top = glm::mix(t.texel(i, j + 1), t.texel(i + 1, j + 1), fx);
  return glm::mix(bottom, top, fy);
}

// GL_NEAREST with CLAMP_TO_EDGE (the depth textures).
glm::vec4 nearest(const Frame& t, glm::vec2 uv) {
  return t.texel(static_cast<int>(std::floor(uv.x * static_cast<float>(t.w))),
                 static_cast<int>(std::floor(uv.y * static_cast<float>(t.h))));
}

// One pass into a w x h target: each fragment's colour at its centre, stored as RGBA8 stores it.
Frame drawQuad(int w, int h, const std::function<glm::vec4(glm::vec2 uv)>& shade) {
  Frame f{w, h, {}};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const glm::vec4 c = shade({(static_cast<float>(x) + 0.5f) / static_cast<float>(w),
                                 (static_cast<float>(y) + 0.5f) / static_cast<float>(h)});
      f.px.push_back(glm::round(glm::clamp(c, 0.0f, 1.0f) * 255.0f) / 255.0f);
    }
  return f;
}

// k * (1/w, 1/h, sqrt(2)/2/w, sqrt(2)/2/h), as the course programs computed u_step.
glm::vec4 courseStep(float k, int w, int h) {
  const float d = 0.70710678f;
  return k * glm::vec4(1.0f / static_cast<float>(w), 1.0f / static_cast<float>(h),
                       d / static_cast<float>(w), d / static_cast<float>(h));
}

glm::vec4 grey(float v) { return {v, v, v, 1.0f}; }

// ---- The course's passes: Nhan's Resources/Shaders/*.fs, omyto's Shaders/Effects/*.glsl ----

Frame nhanBw(const Frame& in) {  // FSBW.fs: inverted, then 0.3 / 0.59 / 0.11
  return drawQuad(in.w, in.h, [&](glm::vec2 uv) {
    const glm::vec4 c = glm::vec4(1.0f) - linear(in, uv);
    return grey(0.3f * c.r + 0.59f * c.g + 0.11f * c.b);
  });
}

Frame nhanBlur(const Frame& in) {  // FSBlur.fs: a 3x3 kernel 1 2 1 / 16, 1/300 apart
  const float o = 1.0f / 300.0f;
  return drawQuad(in.w, in.h, [&](glm::vec2 uv) {
    glm::vec3 sum(0.0f);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const float weight = static_cast<float>((2 - std::abs(dx)) * (2 - std::abs(dy))) / 16.0f;
        sum += glm::vec3(linear(in, uv + o * glm::vec2(dx, dy))) * weight;
      }
    return glm::vec4(sum, 1.0f);
  });
}

float courseBrightness(glm::vec3 c) { return 0.3f * c.x + 0.59f * c.y + 0.11f * c.z; }

// Within this of the limit, a mediump step (relative precision 2^-10) may fall either way.
constexpr float kMediumpReach = 1.0f / 1024.0f;

// FSPreBloom: the colour where its brightness reaches the limit, else black. Within mediump's
// reach of the limit, the side `drawn` (the pass drawn alone) took.
Frame prebloom(const Frame& in, float limit, const Frame& drawn) {
  return drawQuad(in.w, in.h, [&](glm::vec2 uv) {
    const glm::vec3 c = linear(in, uv);
    const float brightness = courseBrightness(c);
    bool bright = brightness >= limit;
    if (std::abs(brightness - limit) < kMediumpReach)
      bright = glm::vec3(linear(drawn, uv)) != glm::vec3(0.0f);
    return glm::vec4(c * (bright ? 1.0f : 0.0f), 1.0f);
  });
}

// Nhan's FSPostBloom.fs: color + 1.2 * blur (alpha too); omyto's: color0 + color1 * u_mix.
Frame postbloom(const Frame& colour, const Frame& blur, float mix) {
  return drawQuad(colour.w, colour.h,
                  [&](glm::vec2 uv) { return linear(colour, uv) + linear(blur, uv) * mix; });
}

Frame omytoBw(const Frame& in) {  // FSBW.glsl
  return drawQuad(in.w, in.h, [&](glm::vec2 uv) {
    const glm::vec4 c = linear(in, uv);
    return grey((c.x + c.y + c.z) / 3.0f);
  });
}

Frame omytoBlur(const Frame& in, float k) {  // FSBlur.glsl: 9 taps, the centre twice
  const glm::vec4 s = courseStep(k, in.w, in.h);
  return drawQuad(in.w, in.h, [&](glm::vec2 uv) {
    auto at = [&](float dx, float dy) { return linear(in, uv + glm::vec2(dx, dy)); };
    return (at(0, 0) * 2.0f + at(s.x, 0) + at(-s.x, 0) + at(0, s.y) + at(0, -s.y) + at(s.z, s.w) +
            at(-s.z, s.w) + at(-s.z, -s.w) + at(s.z, -s.w)) *
           0.1f;
  });
}

struct DofData {
  float k, nearPlane, farPlane, fade, clarity;
};

// FSDOFBlur.glsl (`sharp` empty) and FSDOF.glsl: 9 taps of `blur` weighted by how far from the
// focus each tap's depth is; FSDOF mixes the picture with that by the centre's.
Frame omytoDof(const Frame& depthTex, const Frame& blur, const DofData& d,
               const Frame* sharp = nullptr) {
  const glm::vec4 s = courseStep(d.k, depthTex.w, depthTex.h);
  auto factor = [&](glm::vec2 uv) {
    const float depth = nearest(depthTex, uv).r;
    const float z = -d.farPlane * d.nearPlane / (depth * (d.farPlane - d.nearPlane) - d.farPlane);
    return std::clamp(std::abs(z - d.clarity) / d.fade, 0.0f, 1.0f);
  };
  return drawQuad(depthTex.w, depthTex.h, [&](glm::vec2 uv) {
    const glm::vec2 taps[9] = {{0, 0},    {s.x, 0},     {s.z, s.w}, {0, s.y},   {-s.z, s.w},
                               {-s.x, 0}, {-s.z, -s.w}, {0, -s.y},  {s.z, -s.w}};
    glm::vec4 sum = linear(blur, uv) * 2.0f;
    float total = 2.0f + factor(uv);
    for (int i = 1; i < 9; ++i) {
      const float k = factor(uv + taps[i]);
      sum += linear(blur, uv + taps[i]) * k;
      total += k;
    }
    const glm::vec4 blurred = sum / total;
    return sharp ? glm::mix(linear(*sharp, uv), blurred, factor(uv)) : blurred;
  });
}

// ---- The engine's passes: shaders/post_*.fs ----------------------------------------------

float luminance(glm::vec3 c) { return glm::dot(c, glm::vec3(0.2126f, 0.7152f, 0.0722f)); }

Frame engineBw(const Frame& in) {
  return drawQuad(in.w, in.h, [&](glm::vec2 uv) { return grey(luminance(linear(in, uv))); });
}

// post_box.fs.glsl: the mean of 4 bilinear fetches at +-d around uv.
glm::vec3 boxMean(const Frame& in, glm::vec2 uv, glm::vec2 d) {
  return 0.25f * (glm::vec3(linear(in, uv + glm::vec2(-d.x, -d.y))) +
                  glm::vec3(linear(in, uv + glm::vec2(d.x, -d.y))) +
                  glm::vec3(linear(in, uv + glm::vec2(-d.x, d.y))) +
                  glm::vec3(linear(in, uv + glm::vec2(d.x, d.y))));
}

// post_down.fs: a smaller copy, 4 bilinear fetches a quarter of a target texel from its centre
// averaged.
Frame engineDown(const Frame& in, int w, int h) {
  const glm::vec2 d = 0.25f / glm::vec2(static_cast<float>(w), static_cast<float>(h));
  return drawQuad(w, h, [&](glm::vec2 uv) { return glm::vec4(boxMean(in, uv, d), 1.0f); });
}

// One direction of the separable blur: 9 Gaussian taps in 5 bilinear fetches, k texels apart.
Frame engineBlur(const Frame& in, float k, glm::vec2 direction) {
  const glm::vec2 step =
      k * direction / glm::vec2(static_cast<float>(in.w), static_cast<float>(in.h));
  return drawQuad(in.w, in.h, [&](glm::vec2 uv) {
    auto at = [&](float n) { return glm::vec3(linear(in, uv + step * n)); };
    const glm::vec3 sum = at(0) * 0.2270270270f +
                          (at(1.3846153846f) + at(-1.3846153846f)) * 0.3162162162f +
                          (at(3.2307692308f) + at(-3.2307692308f)) * 0.0702702703f;
    return glm::vec4(sum, 1.0f);
  });
}

// post_down_blur.fs: the 9 taps of post_blur's kernel k target texels apart, over a copy of `in`
// half its size: each tap one filtered fetch at the corner of 2x2 texels of `in`.
Frame engineDownBlur(const Frame& in, float k, glm::vec2 direction) {
  const int w = in.w / 2, h = in.h / 2;
  const glm::vec2 step = k * direction / glm::vec2(static_cast<float>(w), static_cast<float>(h));
  const float weights[] = {924, 792, 495, 220, 66};
  return drawQuad(w, h, [&](glm::vec2 uv) {
    glm::vec3 sum = weights[0] * glm::vec3(linear(in, uv));
    for (int n = 1; n <= 4; ++n)
      sum += weights[n] * (glm::vec3(linear(in, uv + step * static_cast<float>(n))) +
                           glm::vec3(linear(in, uv - step * static_cast<float>(n))));
    return glm::vec4(sum / 4070.0f, 1.0f);
  });
}

// post_bright.fs: at a w x h size, the mean of each texel's four quadrants, each the mean of 4
// bilinear fetches keeping only what is brighter than the threshold.
Frame engineBright(const Frame& in, int w, int h, float threshold) {
  const glm::vec2 texel = 1.0f / glm::vec2(static_cast<float>(w), static_cast<float>(h));
  const glm::vec2 q = 0.25f * texel, d = 0.125f * texel;
  auto bright = [&](glm::vec2 centre) {
    const glm::vec3 c = boxMean(in, centre, d);
    const float l = luminance(c);
    return c * (std::max(l - threshold, 0.0f) / std::max(l, 1e-4f));
  };
  return drawQuad(w, h, [&](glm::vec2 uv) {
    return glm::vec4(
        0.25f * (bright(uv + glm::vec2(-q.x, -q.y)) + bright(uv + glm::vec2(q.x, -q.y)) +
                 bright(uv + glm::vec2(-q.x, q.y)) + bright(uv + glm::vec2(q.x, q.y))),
        1.0f);
  });
}

const glm::vec2 kAcross{1.0f, 0.0f}, kDown{0.0f, 1.0f};

// post_glow.vs + .fs, PassDraw::AddGrid: `glow` (a sum of smaller frames, filtered) read at the
// corners of square cells `cell` pixels wide from the bottom left, times mix, bilinear between
// them over each cell and added to `frame`; a cell whose corners all add less than half a step
// of a byte is left out.
Frame engineAddGrid(const Frame& frame, const std::function<glm::vec3(glm::vec2 uv)>& glow,
                    int cell, float mix) {
  const glm::vec2 size(static_cast<float>(frame.w), static_cast<float>(frame.h));
  const float side = static_cast<float>(cell);
  return drawQuad(frame.w, frame.h, [&](glm::vec2 uv) {
    const glm::vec2 at = uv * size, corner = glm::floor(at / side) * side;
    auto read = [&](float i, float j) {
      return glow((corner + side * glm::vec2(i, j)) / size) * mix;
    };
    const glm::vec3 a = read(0, 0), b = read(1, 0), c = read(0, 1), d = read(1, 1);
    const glm::vec3 most = glm::max(glm::max(a, b), glm::max(c, d));
    const glm::vec2 f = (at - corner) / side;
    const glm::vec3 g = std::max({most.r, most.g, most.b}) < 0.5f / 255.0f
                            ? glm::vec3(0.0f)
                            : glm::mix(glm::mix(a, b, f.x), glm::mix(c, d, f.x), f.y);
    return glm::vec4(glm::vec3(linear(frame, uv)) + g, 1.0f);
  });
}

// The engine's bloom: bright parts at an eighth of the size, blurred there and, halved, at 1/16,
// added to the frame's copy over cells of 16 pixels.
struct Bloom {
  Frame eighth, sixteenth, out;  // targets 4 and 6, and the screen
};
Bloom engineBloom(const Frame& in) {
  const Frame bright = engineBright(in, in.w / 8, in.h / 8, 0.7f);
  Bloom b;
  b.eighth = engineBlur(engineBlur(bright, 1.0f, kAcross), 1.0f, kDown);
  b.sixteenth = engineBlur(engineDownBlur(bright, 1.0f, kAcross), 1.0f, kDown);
  int glowing = 0;
  for (const glm::vec4& p : b.sixteenth.px) glowing += p.r + p.g + p.b > 0.02f;
  EXPECT_GT(glowing, 0) << "nothing bright enough to glow: the test shows little";
  auto glow = [&](glm::vec2 uv) {
    return glm::vec3(linear(b.eighth, uv)) + glm::vec3(linear(b.sixteenth, uv));
  };
  b.out = engineAddGrid(in, glow, 16, 0.8f);
  return b;
}

// ---- Comparing ------------------------------------------------------------------------------

PixelTally compare(const Pixels& got, const Frame& want) {
  PixelTally tally(kTolerance);
  EXPECT_EQ(got.width, want.w);
  EXPECT_EQ(got.height, want.h);
  if (got.width != want.w || got.height != want.h) return tally;
  for (int y = 0; y < got.height; ++y)
    for (int x = 0; x < got.width; ++x)
      tally.add(x, y, got.at(x, y), want.texel(x, got.height - 1 - y) * 255.0f);
  return tally;
}

// Every pixel within kTolerance.
::testing::AssertionResult matches(const Pixels& got, const Frame& want) {
  const PixelTally tally = compare(got, want);
  if (tally.bad == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << tally.summary();
}

// A long chain: each pass keeps a byte per channel, and GL leaves the precision of filtering and
// of default-precision samplers to the implementation, so the roundings of many passes add up:
// every pixel within kChainTolerance, and all but 1% of them within kTolerance.
constexpr float kChainTolerance = 3.0f;
::testing::AssertionResult chainMatches(const Pixels& got, const Frame& want) {
  const PixelTally tally = compare(got, want);
  PixelTally loose(kChainTolerance);
  for (int y = 0; y < got.height && got.width == want.w; ++y)
    for (int x = 0; x < got.width; ++x)
      loose.add(x, y, got.at(x, y), want.texel(x, got.height - 1 - y) * 255.0f);
  if (loose.bad == 0 && tally.bad <= tally.checked / 100) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << tally.summary() << "; " << loose.summary();
}

// ---- The fixture: tarea10 at 64x48 with an EM.txt's effects and the engine's ---------------

// The depth texture as 24 bits in a pixel's RGB, drawn through a pass of the test's own; its
// sampler highp, or of the default precision (lowp) as the course's shaders declare theirs.
const char* const kDepthShader = R"(#version 300 es
precision highp float;
precision highp int;
uniform PRECISION sampler2D u_depthTexture;
in vec2 v_uv;
out vec4 fragColor;
void main() {
  highp float depth = texture(u_depthTexture, v_uv).r;
  uint n = uint(depth * 16777215.0 + 0.5);
  fragColor = vec4(float(n >> 16u), float((n >> 8u) & 255u), float(n & 255u), 255.0) / 255.0;
}
)";

class PostEffectsGpu : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    context_ = GlContext::createHeadless(kW, kH, error);
    ASSERT_TRUE(context_) << "no headless OpenGL ES context, so no post effect test: " << error;
  }
  void TearDown() override {
    depthHigh_.reset();
    depthDefault_.reset();
    fx_.reset();
    renderer_.reset();
    context_.reset();
  }

  // tarea10 with the EM.txt `em` (none: the engine's effects only), uploaded; no errors.
  ::testing::AssertionResult load(const fs::path& em = {}) {
    LoadOptions o;
    o.sm = defaultScene();
    o.em = em;
    o.engineShaders = test::kEngineShaders;
    o.effectsNeeded = true;
    Diagnostics d;
    scene_ = loadScene(o, d);
    if (!scene_ || d.hasErrors())
      return ::testing::AssertionFailure() << "tarea10 with " << em << " does not load:\n"
                                           << format(d);
    renderer_ = Renderer::create(*scene_, d);
    if (!renderer_) return ::testing::AssertionFailure() << "no renderer:\n" << format(d);
    fx_ = PostEffects::create(*scene_, d);
    if (d.hasErrors()) return ::testing::AssertionFailure() << "effects:\n" << format(d);
    view_ = View::of(scene_->camera, 0.0, kW, kH);
    return ::testing::AssertionSuccess();
  }

  size_t effect(const std::string& name) const {
    const std::optional<size_t> i = findEffect(scene_->effects, name);
    EXPECT_TRUE(i) << name << " not among " << effectList(scene_->effects);
    return i.value_or(0);
  }

  // The frame drawn straight: what the scene puts in FBO 1.
  Pixels straight(const View& view) {
    context_->makeCurrent();
    renderer_->draw(view);
    return renderer_->readPixels(view.width, view.height);
  }
  Pixels straight() { return straight(view_); }

  // The frame through `effect`, `times` times over.
  Pixels through(PostEffects& fx, const PostEffect& effect, const View& view, int times = 1) {
    context_->makeCurrent();
    std::string error;
    for (int i = 0; i < times; ++i)
      EXPECT_TRUE(fx.draw(*renderer_, effect, view, context_->target().framebuffer(), error))
          << error;
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    return renderer_->readPixels(view.width, view.height);
  }
  // ... through Scene::effects[index].
  Pixels through(size_t index, const View& view, int times = 1) {
    return through(*fx_, scene_->effects.at(index), view, times);
  }
  Pixels through(size_t index) { return through(index, view_); }

  // Effect `index`'s first `count` passes, the last drawn onto the screen instead of its
  // target: what that target holds after them (a course effect's targets are the frame's size).
  Pixels passesAlone(size_t index, size_t count) {
    const PostEffect& e = scene_->effects.at(index);
    EXPECT_EQ(std::count(e.divisors.begin(), e.divisors.end(), 1),
              static_cast<long>(e.divisors.size()));
    PostEffect first = e;
    first.passes.resize(count);
    first.passes.back().target = 0;
    return through(*fx_, first, view_);
  }

  // The course's bloom's first pass: where the frame's brightness is within mediump's reach of
  // the limit the step may fall either way, and the model takes the side the GPU took; away from
  // it the GPU must take the model's.
  Frame prebloomAsDrawn(size_t bloom, const Frame& in, float limit, int& eitherWay) {
    const Pixels drawn = passesAlone(bloom, 1);
    const Frame model = prebloom(in, limit, fromPixels(drawn));
    eitherWay = 0;
    for (const glm::vec4& c : in.px)
      eitherWay += std::abs(courseBrightness(c) - limit) < kMediumpReach;
    EXPECT_TRUE(matches(drawn, model)) << "the prebloom pass drawn alone";
    return model;
  }

  // The scene's depth texture (FBO 1's) as a pass reads it through a highp sampler, or through
  // one of the default precision (which may read fewer bits), through a pass of the test's.
  Frame sceneDepth(bool highp = true) {
    std::optional<PostEffects>& fx = highp ? depthHigh_ : depthDefault_;
    if (!fx) {
      Scene s;
      s.camera = scene_->camera;
      s.effectsNeeded = true;
      Shader shader;
      shader.vsPath = (test::kEngineShaders / "post.vs").string();
      shader.fsPath = "depth.fs";
      shader.vsSource = test::readFile(shader.vsPath);
      shader.fsSource = test::replacedOnce(kDepthShader, "PRECISION", highp ? "highp" : "");
      shader.kind = ShaderKind::Effect;
      s.effectShaders.push_back(shader);
      Diagnostics d;
      fx = PostEffects::create(s, d);
      EXPECT_FALSE(d.hasErrors()) << format(d);
    }
    const EffectPass pass{"depth", 0, {depth(1), kNone, kNone}, 0, {}, 0};
    const Pixels p = through(*fx, PostEffect{0, "depth", false, {1}, {pass}}, view_);
    Frame f = fromPixels(p);
    for (size_t i = 0; i < f.px.size(); ++i) {
      const glm::vec4 c = glm::round(f.px[i] * 255.0f);
      f.px[i] = glm::vec4((c.r * 65536.0f + c.g * 256.0f + c.b) / 16777215.0f);
    }
    return f;
  }

  std::optional<GlContext> context_;
  std::optional<Scene> scene_;
  std::optional<Renderer> renderer_;
  std::optional<PostEffects> fx_, depthHigh_, depthDefault_;
  View view_;
};

// ---- Every effect of both corpus files renders ----------------------------------------------

TEST_F(PostEffectsGpu, EveryCorpusEffectDrawsThroughItsOwnShaders) {
  for (const char* entry : {kNhan, kOmyto}) {
    REQUIRE_CORPUS(entry);
    SCOPED_TRACE(entry);
    ASSERT_TRUE(load(corpusEm(entry)));
    const Pixels plain = straight();
    size_t fromFile = 0;
    for (size_t i = 0; i < scene_->effects.size(); ++i) {
      const PostEffect& e = scene_->effects[i];
      EXPECT_TRUE(fx_->drawable(e)) << e.name;
      if (e.engine) continue;
      ++fromFile;
      for (const EffectPass& p : e.passes)
        EXPECT_NE(scene_->effectShaders.at(static_cast<size_t>(p.shader)).fsPath.find(entry),
                  std::string::npos)
            << e.name << " pass " << p.name << ": not the corpus's shader";
      EXPECT_NE(through(i).rgba, plain.rgba) << e.name << " changes nothing";
    }
    EXPECT_EQ(fromFile, std::string(entry) == kNhan ? 4u : 5u);
  }
}

TEST_F(PostEffectsGpu, CorpusShadersSamplersAreTheirNumberedInputs) {
  for (const char* entry : {kNhan, kOmyto}) {
    REQUIRE_CORPUS(entry);
    SCOPED_TRACE(entry);
    ASSERT_TRUE(load(corpusEm(entry)));
    for (size_t i = 0; i < scene_->effectShaders.size(); ++i) {
      const ShaderProgram* program = fx_->program(i);
      ASSERT_TRUE(program) << scene_->effectShaders[i].fsPath;
      for (const UniformSlot& u : program->uniforms()) {
        if (u.type != GL_SAMPLER_2D) continue;
        ASSERT_EQ(u.name.rfind("u_texture", 0), 0u) << u.name << ": GL reports the real name";
        EXPECT_EQ(u.role, UniformRole::EffectInput) << scene_->effectShaders[i].fsPath;
        EXPECT_EQ(u.index, std::stoi(u.name.substr(9))) << scene_->effectShaders[i].fsPath;
      }
    }
  }
}

// ---- The course's effects against the model -------------------------------------------------

TEST_F(PostEffectsGpu, NhansBlackAndWhiteInvertsThenWeighs) {
  REQUIRE_CORPUS(kNhan);
  ASSERT_TRUE(load(corpusEm(kNhan)));
  const Frame in = fromPixels(straight());
  EXPECT_TRUE(matches(through(effect("BW")), nhanBw(in))) << "Nhan's BW";
}

TEST_F(PostEffectsGpu, NhansBlurAndBloom) {
  REQUIRE_CORPUS(kNhan);
  ASSERT_TRUE(load(corpusEm(kNhan)));
  const Frame in = fromPixels(straight());
  EXPECT_TRUE(matches(through(effect("Blur")), nhanBlur(in))) << "Nhan's Blur";
  // Its blur reads no u_step: the five blurs are the same, whatever OtherData says. Over a
  // picture of bright parts on black, the sub-texel weights of five such blurs (whose precision
  // GL leaves to the implementation) add up to 4/255 at the edges: so each pass is checked over
  // what the GPU drew before it.
  const size_t bloom = effect("Bloom");
  int eitherWay = 0;
  Frame before = prebloomAsDrawn(bloom, in, 0.5f, eitherWay);
  EXPECT_LT(eitherWay, kW * kH / 100) << "pixels whose step may fall either way";
  for (size_t pass = 1; pass <= 5; ++pass) {
    const Pixels drawn = passesAlone(bloom, pass + 1);
    EXPECT_TRUE(matches(drawn, nhanBlur(before))) << "Nhan's Bloom, blur " << pass;
    before = fromPixels(drawn);
  }
  EXPECT_TRUE(matches(through(bloom), postbloom(in, before, 1.2f))) << "Nhan's PostBloom";
}

TEST_F(PostEffectsGpu, OmytosBlackAndWhiteAveragesTheChannels) {
  REQUIRE_CORPUS(kOmyto);
  ASSERT_TRUE(load(corpusEm(kOmyto)));
  const Frame in = fromPixels(straight());
  const Pixels got = through(effect("BW"));
  EXPECT_TRUE(matches(got, omytoBw(in))) << "omyto's BW";
  EXPECT_EQ(through(effect("0")).rgba, got.rgba) << "ID 0 is BW";
}

TEST_F(PostEffectsGpu, OmytosNineTapBlurClampsAtTheEdges) {
  REQUIRE_CORPUS(kOmyto);
  ASSERT_TRUE(load(corpusEm(kOmyto)));
  const Frame in = fromPixels(straight());
  const Pixels got = through(effect("BLUR"));
  EXPECT_TRUE(matches(got, omytoBlur(in, 5.0f))) << "omyto's BLUR (k = 5)";
  // The model is sharp enough to tell: a blur of another step, or a repeating edge, is off.
  EXPECT_GT(compare(got, omytoBlur(in, 4.0f)).bad, 0) << "k = 4 would be right too";
}

TEST_F(PostEffectsGpu, OmytosBloomChainPingPongsBetweenTwoFbos) {
  REQUIRE_CORPUS(kOmyto);
  ASSERT_TRUE(load(corpusEm(kOmyto)));
  const Frame in = fromPixels(straight());
  int eitherWay = 0;
  Frame fbo2 = prebloomAsDrawn(effect("BLOOM"), in, 0.8f, eitherWay), fbo3;
  EXPECT_LT(eitherWay, kW * kH / 100) << "pixels whose step may fall either way";
  int bright = 0;
  for (const glm::vec4& c : fbo2.px) bright += c.r + c.g + c.b > 0.0f;
  EXPECT_GT(bright, 0) << "nothing in the frame reaches the limit: the test shows little";
  fbo3 = omytoBlur(fbo2, 5.0f);
  fbo2 = omytoBlur(fbo3, 17.0f);
  fbo3 = omytoBlur(fbo2, 31.0f);
  fbo2 = omytoBlur(fbo3, 43.0f);
  fbo3 = omytoBlur(fbo2, 63.0f);
  EXPECT_TRUE(matches(through(effect("bloom")), postbloom(in, fbo3, 1.5f))) << "omyto's BLOOM";
}

TEST_F(PostEffectsGpu, OmytosDepthOfFieldWeighsByTheDepthTexture) {
  REQUIRE_CORPUS(kOmyto);
  ASSERT_TRUE(load(corpusEm(kOmyto)));
  const Frame in = fromPixels(straight());
  // Its samplers are of the default precision: the depth as such a sampler reads it here.
  const Frame z = sceneDepth(false);
  int sharp = 0, blurred = 0;  // the test needs both near the focus and away from it
  for (const glm::vec4& d : z.px) {
    const float dist = -500.0f * 0.1f / (d.r * (500.0f - 0.1f) - 500.0f);
    sharp += std::abs(dist - 5.0f) < 15.0f;
    blurred += std::abs(dist - 5.0f) >= 15.0f;
  }
  EXPECT_GT(sharp, 0);
  EXPECT_GT(blurred, 0);
  Frame fbo2 = omytoDof(z, in, {5.0f, 0.1f, 500.0f, 15.0f, 5.0f});
  const Frame fbo3 = omytoDof(z, fbo2, {9.0f, 0.1f, 500.0f, 15.0f, 5.0f});
  fbo2 = omytoDof(z, fbo3, {16.0f, 0.1f, 500.0f, 15.0f, 5.0f});
  const Frame want = omytoDof(z, fbo2, {1.0f, 0.1f, 500.0f, 15.0f, 5.0f}, &in);
  EXPECT_TRUE(chainMatches(through(effect("DOF")), want)) << "omyto's DOF";
}

// ---- The engine's effects against the model -------------------------------------------------

TEST_F(PostEffectsGpu, EnginesBwBlurBloomAndDof) {
  ASSERT_TRUE(load());
  const Frame in = fromPixels(straight());
  EXPECT_TRUE(matches(through(effect("bw")), engineBw(in))) << "the engine's bw";

  const Frame across = engineBlur(in, 2.0f, kAcross);
  EXPECT_TRUE(matches(through(effect("blur")), engineBlur(across, 2.0f, kDown)))
      << "the engine's blur";

  EXPECT_TRUE(matches(through(effect("bloom")), engineBloom(in).out)) << "the engine's bloom";

  // A blurred copy a quarter of the size, mixed in by the distance from the focus.
  const Frame z = sceneDepth();
  const Frame soft =
      engineBlur(engineBlur(engineDown(in, kW / 4, kH / 4), 1.0f, kAcross), 1.0f, kDown);
  const float n = view_.nearPlane, f = view_.farPlane;
  const float focus = glm::length(scene_->camera.target - scene_->camera.position);
  const float fade = std::max(focus * 0.5f, n);
  int mixed = 0;
  const Frame want = drawQuad(kW, kH, [&](glm::vec2 uv) {
    const float d = nearest(z, uv).r;
    const float k = std::clamp(std::abs(f * n / (f - d * (f - n)) - focus) / fade, 0.0f, 1.0f);
    mixed += k > 0.0f && k < 1.0f;
    return glm::vec4(glm::mix(glm::vec3(linear(in, uv)), glm::vec3(linear(soft, uv)), k), 1.0f);
  });
  EXPECT_GT(mixed, 0) << "no pixel between sharp and blurred: the test shows little";
  EXPECT_TRUE(matches(through(effect("dof")), want)) << "the engine's dof";
}

// Bloom's levels over a frame of the test's own, dark with a white band down its left and bright
// squares, which glow at both sizes: each level and the picture against the model.
TEST_F(PostEffectsGpu, EnginesBloomLevelsOverBrightSquares) {
  ASSERT_TRUE(load());
  const size_t bloom = effect("bloom");
  (void)through(bloom);  // makes the targets
  Frame in{kW, kH, std::vector<glm::vec4>(kW * kH, glm::vec4(0.1f, 0.15f, 0.2f, 1.0f))};
  auto rect = [&](int x0, int y0, int w, int h, glm::vec4 c) {
    for (int y = y0; y < y0 + h; ++y)
      for (int x = x0; x < x0 + w; ++x) in.px[static_cast<size_t>(y * kW + x)] = c;
  };
  auto square = [&](int x0, int y0, int side, glm::vec4 c) { rect(x0, y0, side, side, c); };
  rect(0, 0, 21, kH, glm::vec4(1.0f, 0.95f, 0.8f, 1.0f));
  square(40, 24, 6, glm::vec4(0.3f, 1.0f, 1.0f, 1.0f));
  square(30, 4, 2, glm::vec4(1.0f, 1.0f, 1.0f, 1.0f));
  std::vector<uint8_t> bytes;
  for (const glm::vec4& c : in.px)
    for (int k = 0; k < 4; ++k) bytes.push_back(static_cast<uint8_t>(std::lround(c[k] * 255.0f)));
  const RenderTarget* frame = fx_->drawnTarget(1);
  ASSERT_NE(frame, nullptr);
  glBindTexture(GL_TEXTURE_2D, frame->colourTexture());
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  for (glm::vec4& c : in.px) c = glm::round(c * 255.0f) / 255.0f;

  std::string error;
  ASSERT_TRUE(
      fx_->drawPasses(scene_->effects.at(bloom), view_, context_->target().framebuffer(), error))
      << error;
  const Bloom want = engineBloom(in);
  int strong = 0;
  for (const glm::vec4& p : want.sixteenth.px) strong += p.r > 0.05f;
  EXPECT_GT(strong, 0) << "the squares hardly glow at 1/16: the test shows little";
  ASSERT_NE(fx_->drawnTarget(6), nullptr);
  EXPECT_TRUE(matches(fx_->drawnTarget(4)->readPixels(), want.eighth)) << "the glow at 1/8";
  EXPECT_TRUE(matches(fx_->drawnTarget(6)->readPixels(), want.sixteenth)) << "the glow at 1/16";
  EXPECT_TRUE(matches(renderer_->readPixels(kW, kH), want.out)) << "the picture";
}

// A frame whose sides are not whole cells (56 x 40: three and a half by two and a half): the
// last cells reach past it, and nothing is drawn there, on a screen larger than the frame.
TEST_F(PostEffectsGpu, BloomOverPartCellsDrawsNothingPastTheFrame) {
  ASSERT_TRUE(load());
  const View small = View::of(scene_->camera, 0.0, 56, 40);
  const Frame in = fromPixels(straight(small));
  context_->makeCurrent();
  glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_TRUE(matches(through(effect("bloom"), small), engineBloom(in).out));
  const Pixels screen = renderer_->readPixels(kW, kH);
  int past = 0, changed = 0;
  const uint8_t cleared[4] = {51, 102, 153, 255};
  for (int row = 0; row < kH; ++row)  // top first
    for (int x = 0; x < kW; ++x) {
      if (x < small.width && kH - 1 - row < small.height) continue;
      ++past;
      changed += std::memcmp(screen.at(x, row), cleared, 4) != 0;
    }
  EXPECT_GT(past, 0);
  EXPECT_EQ(changed, 0) << "of " << past << " pixels past the frame";
}

// A multisampled screen (a window's) takes no blit: bloom's frame pass draws its quad there,
// and the picture, resolved, is the one drawn onto a plain screen.
TEST_F(PostEffectsGpu, BloomOntoAMultisampledScreenCopiesTheFrameByAQuad) {
  ASSERT_TRUE(load());
  const Pixels plain = through(effect("bloom"));
  context_->makeCurrent();
  gl::Renderbuffer colour = gl::Renderbuffer::create();
  glBindRenderbuffer(GL_RENDERBUFFER, colour.get());
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, kW, kH);
  gl::Framebuffer screen = gl::Framebuffer::create();
  glBindFramebuffer(GL_FRAMEBUFFER, screen.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour.get());
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLE_BUFFERS, &samples);
  ASSERT_EQ(samples, 1) << "the screen is not multisampled: the test shows nothing";
  std::string error;
  ASSERT_TRUE(
      fx_->draw(*renderer_, scene_->effects.at(effect("bloom")), view_, screen.get(), error))
      << error;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, screen.get());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, context_->target().framebuffer());
  glBlitFramebuffer(0, 0, kW, kH, 0, 0, kW, kH, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, context_->target().framebuffer());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_TRUE(matches(renderer_->readPixels(kW, kH), fromPixels(plain)));
}

// ---- Ping-pong in any order: an EM.txt of the test's own ------------------------------------

const char* const kQuadVs = R"(attribute vec3 a_posL;
attribute vec2 a_uv;
varying vec2 v_uv;
void main() { v_uv = a_uv; gl_Position = vec4(a_posL, 1.0); }
)";
// Input 0 moved k texels left, its channels turned and a constant added: passes do not commute.
const char* const kShiftFs = R"(precision mediump float;
uniform sampler2D u_texture0;
uniform vec4 u_step;
uniform float u_data[2];
varying vec2 v_uv;
void main() {
  vec3 c = texture2D(u_texture0, v_uv + vec2(u_step.x, 0.0)).gbr;
  gl_FragColor = vec4(c * 0.75 + vec3(u_data[1], 0.05, 0.1), 1.0);
}
)";
const char* const kTwoFs = R"(precision mediump float;
uniform sampler2D u_texture0;
uniform sampler2D u_texture1;
varying vec2 v_uv;
void main() {
  gl_FragColor = vec4(texture2D(u_texture0, v_uv).rgb * 0.6 +
                      texture2D(u_texture1, v_uv).brg * 0.4, 1.0);
}
)";
const char* const kThreeFs = R"(precision mediump float;
uniform sampler2D u_map1;
uniform sampler2D u_map2;
uniform sampler2D u_map3;
varying vec2 v_uv;
void main() {
  gl_FragColor = vec4(texture2D(u_map1, v_uv).rgb * 0.5 + texture2D(u_map2, v_uv).gbr * 0.3 +
                      texture2D(u_map3, v_uv).brg * 0.2, 1.0);
}
)";

std::string emPass(int id, int shader, const char* inputs, int target, const char* data) {
  return "PassID " + std::to_string(id) + "\nPassName p" + std::to_string(id) + "\n   ShaderID " +
         std::to_string(shader) + "\n   Textures: " + inputs +
         "\n   Target: " + std::to_string(target) + "\n   OtherData: " + data + "\n";
}

const char* const kPingPongEm = R"(#Shaders: 3
ID 0
VSFile: quad.vs
FSFile: shift.fs
ID 1
VSFile: quad.vs
FSFile: two.fs
ID 2
VSFile: quad.vs
FSFile: three.fs

#FBO
NoFBO 4

#Effects: 2
ID 0
Name PingPong
NoPasses: 4
)";

Frame shift(const Frame& in, float k, float add) {
  return drawQuad(in.w, in.h, [&](glm::vec2 uv) {
    const glm::vec4 c = linear(in, uv + glm::vec2(k / static_cast<float>(in.w), 0.0f));
    return glm::vec4(glm::vec3(c.g, c.b, c.r) * 0.75f + glm::vec3(add, 0.05f, 0.1f), 1.0f);
  });
}

TEST_F(PostEffectsGpu, PassesPingPongBetweenFbosInAnyOrder) {
  test::TempDir dir;
  test::writeFile(dir / "quad.vs", kQuadVs);
  test::writeFile(dir / "shift.fs", kShiftFs);
  test::writeFile(dir / "two.fs", kTwoFs);
  test::writeFile(dir / "three.fs", kThreeFs);
  test::writeFile(
      dir / "EM.txt",
      std::string(kPingPongEm) + emPass(0, 0, "1c, 0, 0", 3, "3.0, 0.2") +
          emPass(1, 0, "3c, 0, 0", 2, "5.0, 0.0") + emPass(2, 0, "2c, 0, 0", 3, "2.0, 0.3") +
          emPass(3, 1, "3c, 2c, 0", 0, "0.0") + "ID 1\nName Order\nNoPasses: 4\n" +
          emPass(0, 0, "1c, 0, 0", 2, "1.0, 0.1") + emPass(1, 0, "2c, 0, 0", 4, "4.0, 0.25") +
          emPass(2, 0, "4c, 0, 0", 3, "2.0, 0.0") + emPass(3, 2, "3c, 1c, 4c", 0, "0.0"));
  ASSERT_TRUE(load(dir / "EM.txt"));
  const Frame in = fromPixels(straight());

  // 1 -> 3 -> 2 -> 3, then 3 and 2 (both written by earlier passes) -> the screen.
  const Frame p3 = shift(in, 3.0f, 0.2f);
  const Frame p2 = shift(p3, 5.0f, 0.0f);
  const Frame p3b = shift(p2, 2.0f, 0.3f);
  const Frame pingPong = drawQuad(kW, kH, [&](glm::vec2 uv) {
    const glm::vec4 a = linear(p3b, uv), b = linear(p2, uv);
    return glm::vec4(glm::vec3(a) * 0.6f + glm::vec3(b.b, b.r, b.g) * 0.4f, 1.0f);
  });
  const Pixels got = through(effect("PingPong"));
  EXPECT_TRUE(matches(got, pingPong)) << "1->3, 3->2, 2->3, 3c 2c->0";
  // Were FBO 3's first picture read in the end, or the passes run in another order, it shows.
  const Frame wrong = drawQuad(kW, kH, [&](glm::vec2 uv) {
    const glm::vec4 a = linear(p3, uv), b = linear(p2, uv);
    return glm::vec4(glm::vec3(a) * 0.6f + glm::vec3(b.b, b.r, b.g) * 0.4f, 1.0f);
  });
  EXPECT_GT(compare(got, wrong).bad, kW * kH / 2);

  // 1 -> 2 -> 4 -> 3, then 3, the scene and 4 (numbered from 1 in the shader) -> the screen.
  const Frame q2 = shift(in, 1.0f, 0.1f);
  const Frame q4 = shift(q2, 4.0f, 0.25f);
  const Frame q3 = shift(q4, 2.0f, 0.0f);
  const Frame order = drawQuad(kW, kH, [&](glm::vec2 uv) {
    const glm::vec4 a = linear(q3, uv), b = linear(in, uv), c = linear(q4, uv);
    return glm::vec4(
        glm::vec3(a) * 0.5f + glm::vec3(b.g, b.b, b.r) * 0.3f + glm::vec3(c.b, c.r, c.g) * 0.2f,
        1.0f);
  });
  EXPECT_TRUE(matches(through(effect("order")), order)) << "1->2, 2->4, 4->3, 3c 1c 4c->0";
  EXPECT_TRUE(matches(through(effect("1")), order)) << "ID 1 again, after the other";
}

// ---- Targets: once per size, remade on resize ----------------------------------------------

TEST_F(PostEffectsGpu, TargetsAreMadeOncePerSizeAndRemadeOnResize) {
  REQUIRE_CORPUS(kOmyto);
  ASSERT_TRUE(load(corpusEm(kOmyto)));
  const size_t bloom = effect("BLOOM"), blur = effect("BLUR");
  ASSERT_EQ(scene_->effects[bloom].divisors.size(), 3u) << "NoFBO 3";
  EXPECT_EQ(fx_->targetsMade(), 0u) << "none before a frame";
  const Pixels first = through(bloom);
  EXPECT_EQ(fx_->targetsMade(), 3u);
  EXPECT_EQ(through(bloom, view_, 3).rgba, first.rgba) << "the same frame each time";
  EXPECT_EQ(fx_->targetsMade(), 3u) << "drawn 4 times, made once";

  const View small = View::of(scene_->camera, 0.0, kW / 2, kH / 2);
  through(bloom, small, 3);
  EXPECT_EQ(fx_->targetsMade(), 6u) << "another size: made again, once";
  through(blur, small, 3);
  EXPECT_EQ(fx_->targetsMade(), 6u) << "BLUR uses the same FBO numbers at the same size";

  // The engine's effects: a target is one (number, size); those of another frame size go.
  EXPECT_EQ(effect("bloom"), bloom) << "the file's BLOOM before the engine's";
  std::set<std::tuple<int, int, int>> held;
  size_t made = 6;
  auto draw = [&](const std::string& engineName, const View& v) {
    const auto e =
        std::find_if(scene_->effects.begin(), scene_->effects.end(),
                     [&](const PostEffect& x) { return x.engine && x.name == engineName; });
    ASSERT_NE(e, scene_->effects.end()) << engineName;
    for (size_t n = 0; n < e->divisors.size(); ++n)
      made += held.insert({static_cast<int>(n + 1), std::max(v.width / e->divisors[n], 1),
                           std::max(v.height / e->divisors[n], 1)})
                  .second;
    through(*fx_, *e, v, 2);
    EXPECT_EQ(fx_->targetsMade(), made) << engineName << " at " << v.width << "x" << v.height;
  };
  for (int n : {1, 2, 3}) held.insert({n, kW / 2, kH / 2});
  draw("bloom", small);
  EXPECT_GT(made, 6u) << "the engine's bloom has smaller targets of its own";
  draw("dof", small);
  draw("blur", small);
  draw("bloom", small);
  draw("dof", small);
  const size_t before = made;
  draw("blur", small);
  EXPECT_EQ(made, before);

  // Back to the first size: the small ones are dropped and these made anew, once.
  through(bloom, view_, 2);
  EXPECT_EQ(fx_->targetsMade(), made + 3);
  EXPECT_EQ(through(bloom).rgba, first.rgba) << "and the frame is as before";
}

// ---- An effect drawn into a run of frames ---------------------------------------------------

TEST(PostEffectsVideo, EveryFrameOfARunIsDrawnThroughTheEffect) {
  test::TempDir dir;
  const std::string scene = test::shellQuote(defaultScene().string());
  const std::string common = " --frames 0:0.2:0.1 --size 64x48 -o ";
  const test::CommandResult fx =
      test::runCommand(test::shellQuote(PHONG_BINARY) + " render " + scene + " --effect bw" +
                       common + test::shellQuote((dir / "f%d.png").string()));
  ASSERT_EQ(fx.exitCode, 0) << fx.output;
  const test::CommandResult plain =
      test::runCommand(test::shellQuote(PHONG_BINARY) + " render " + scene + common +
                       test::shellQuote((dir / "p%d.png").string()));
  ASSERT_EQ(plain.exitCode, 0) << plain.output;
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    std::string error;
    const Pixels f = readPng(dir / ("f" + std::to_string(i) + ".png"), error);
    ASSERT_EQ(f.width, kW) << error;
    const Pixels p = readPng(dir / ("p" + std::to_string(i) + ".png"), error);
    ASSERT_EQ(p.width, kW) << error;
    int notGrey = 0, colourful = 0;
    for (size_t k = 0; k < f.rgba.size(); k += 4) {
      const auto spread = [](const uint8_t* c) {
        return std::max({c[0], c[1], c[2]}) - std::min({c[0], c[1], c[2]});
      };
      notGrey += spread(&f.rgba[k]) > 1;
      colourful += spread(&p.rgba[k]) > 1;
    }
    EXPECT_EQ(notGrey, 0) << "pixels not grey through bw";
    EXPECT_GT(colourful, 0) << "the frame without the effect is grey already";
    EXPECT_NE(f.rgba, p.rgba);
    EXPECT_TRUE(matches(f, engineBw(fromPixels(p)))) << "bw over the frame without it";
  }
}

}  // namespace
}  // namespace phong
