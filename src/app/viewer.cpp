#include "app/viewer.h"

#include <glm/mat4x4.hpp>

#include "app/error_overlay.h"
#include "app/panel_ui.h"
#include "gpu/post_effects.h"
#include "gpu/renderer.h"
#include "scene/orbit.h"

namespace phong {
namespace {

using A = ViewerAction;
constexpr const char* kMove = "W/S A/D Q/E move";
constexpr const char* kLook = "arrows or mouse drag look";
constexpr const char* kRedo = "Ctrl+Shift+Z or Ctrl+Y redo";
constexpr const char* kEffects = "F1 no effect, F2.. the effects";

// A new key is a row here (a new action also needs its few lines in Viewer::frame).
constexpr ViewerKey kKeys[] = {
    {Key::W, Mods::Plain, A::Forward, kMove, true},
    {Key::S, Mods::Plain, A::Back, kMove, true},
    {Key::A, Mods::Plain, A::Left, kMove, true},
    {Key::D, Mods::Plain, A::Right, kMove, true},
    {Key::Q, Mods::Plain, A::Down, kMove, true},
    {Key::E, Mods::Plain, A::Up, kMove, true},
    {Key::Left, Mods::Plain, A::TurnLeft, kLook, true},
    {Key::Right, Mods::Plain, A::TurnRight, kLook, true},
    {Key::Up, Mods::Plain, A::TiltUp, kLook, true},
    {Key::Down, Mods::Plain, A::TiltDown, kLook, true},
    {Key::P, Mods::Plain, A::Pause, "P pause", true},
    {Key::L, Mods::Plain, A::Lights, "L lights", true},
    {Key::R, Mods::Plain, A::Reload, "R reload the files", true},
    {Key::Tab, Mods::Plain, A::Panel, "Tab panel", true},
    {Key::S, Mods::Ctrl, A::Save, "Ctrl+S save", true},
    {Key::Z, Mods::Ctrl, A::Undo, "Ctrl+Z undo", true},
    {Key::Z, Mods::CtrlShift, A::Redo, kRedo, false},
    {Key::Y, Mods::Ctrl, A::Redo, kRedo, false},
    {Key::F1, Mods::Plain, A::Effect, kEffects, true, -1},
    {Key::F2, Mods::Plain, A::Effect, kEffects, true, 0},
    {Key::F3, Mods::Plain, A::Effect, "F3 the second effect", false, 1},
    {Key::F4, Mods::Plain, A::Effect, "F4 the third effect", false, 2},
    {Key::F5, Mods::Plain, A::Effect, "F5 the fourth effect", false, 3},
    {Key::F6, Mods::Plain, A::Effect, "F6 the fifth effect", false, 4},
    {Key::F7, Mods::Plain, A::Effect, "F7 the sixth effect", false, 5},
    {Key::F8, Mods::Plain, A::Effect, "F8 the seventh effect", false, 6},
    {Key::F9, Mods::Plain, A::Effect, "F9 the eighth effect", false, 7},
    {Key::F10, Mods::Plain, A::Effect, "F10 the ninth effect", false, 8},
    {Key::F11, Mods::Plain, A::Effect, "F11 the tenth effect", false, 9},
    {Key::F12, Mods::Plain, A::Screenshot, "F12 screenshot", true},
    {Key::Escape, Mods::Plain, A::Quit, "Esc quit", true},
};

bool held(A a) { return a < A::Pause; }

// What each held action moves, in ViewerAction's order.
struct Axis {
  float FlyInput::*field;
  float sign;
};
constexpr Axis kAxes[] = {{&FlyInput::forward, 1}, {&FlyInput::forward, -1}, {&FlyInput::right, -1},
                          {&FlyInput::right, 1},   {&FlyInput::up, -1},      {&FlyInput::up, 1},
                          {&FlyInput::turn, -1},   {&FlyInput::turn, 1},     {&FlyInput::tilt, 1},
                          {&FlyInput::tilt, -1}};
static_assert(std::size(kAxes) == static_cast<size_t>(A::Pause));

// Quit, the screenshot and the panel's own key act even while the panel takes the keyboard.
bool whileTyping(A a) { return a == A::Quit || a == A::Screenshot || a == A::Panel; }

bool holds(const KeyPress& p, Mods m) {
  return m == Mods::Plain || (p.control && (m == Mods::Ctrl || p.shift));
}

}  // namespace

std::span<const ViewerKey> viewerKeys() { return kKeys; }

std::string keyName(const ViewerKey& k) {
  static constexpr const char* kNames[] = {"W",      "A",      "S",      "D",      "Q",   "E",
                                           "arrows", "arrows", "arrows", "arrows", "P",   "L",
                                           "R",      "Z",      "Y",      "F12",    "Esc", "Tab",
                                           "F1",     "F2",     "F3",     "F4",     "F5",  "F6",
                                           "F7",     "F8",     "F9",     "F10",    "F11"};
  static_assert(std::size(kNames) == static_cast<size_t>(Key::Count));
  const char* mods = k.mods == Mods::Ctrl        ? "Ctrl+"
                     : k.mods == Mods::CtrlShift ? "Ctrl+Shift+"
                                                 : "";
  return mods + std::string(kNames[static_cast<size_t>(k.key)]);
}

ViewerInput readInput(Window& window) {
  ViewerInput in;
  in.now = window.time();
  for (size_t k = 0; k < in.presses.size(); ++k) {
    in.presses[k] = window.takePress(static_cast<Key>(k));
    in.down[k] = window.isDown(static_cast<Key>(k));
  }
  in.control = window.controlDown();
  in.dragging = window.mouseDragging();
  window.mouseDelta(in.mouseDx, in.mouseDy);
  window.framebufferSize(in.width, in.height);
  return in;
}

Viewer::Viewer(ViewerSettings settings, ViewerHooks hooks, Panel* panel, MarkerPainter markers,
               std::ostream& out)
    : settings_(std::move(settings)),
      hooks_(std::move(hooks)),
      panel_(panel),
      markers_(std::move(markers)),
      out_(out),
      last_(settings_.clockStart),
      paused_(settings_.paused),
      showLights_(settings_.showLights),
      panelOpen_(settings_.panelOpen && panel),
      orbiting_(settings_.orbit.has_value()) {}

void Viewer::show(const LoadOptions& load, LiveScene live, double time) {
  load_ = load;
  live_.emplace(std::move(live));
  editor_.emplace(load);
  if (!live_->loaded()) return;
  edited_ = live_->scene();
  editor_->loaded(edited_);
  camera_ = FlyCamera(edited_.camera);
  sceneTime_ = time;
  if (!settings_.effect.empty())
    if (std::optional<size_t> e = findEffect(edited_.effects, settings_.effect))
      effect_ = static_cast<int>(*e);
}

void Viewer::chooseEffect(int index) {
  if (!live_ || !live_->loaded()) return;
  const std::vector<PostEffect>& effects = live_->scene().effects;
  if (index >= static_cast<int>(effects.size())) {
    out_ << settings_.prefix << "no effect on F" << index + 2 << ": the scene has "
         << effects.size() << " (" << effectList(effects) << ")\n";
    return;
  }
  effect_ = index;
  if (index < 0) {
    out_ << settings_.prefix << "no effect\n";
    return;
  }
  const PostEffect& e = effects[static_cast<size_t>(index)];
  out_ << settings_.prefix << "effect " << e.name << (e.engine ? " (the engine's)" : "")
       << ", " << e.passes.size() << (e.passes.size() == 1 ? " pass" : " passes") << "\n";
}

bool Viewer::bound(ViewerAction a) const {
  switch (a) {
    case A::Reload:
      return static_cast<bool>(hooks_.filesChanged);
    case A::Screenshot:
      return static_cast<bool>(hooks_.screenshot);
    case A::Quit:
      return static_cast<bool>(hooks_.quit);
    default:
      return true;
  }
}

std::string Viewer::keyList() const {
  std::string line = settings_.prefix;
  const char* previous = nullptr;
  for (const ViewerKey& k : kKeys) {
    if (!k.listed || !bound(k.action) || k.help == previous) continue;
    if (previous) line += ", ";
    line += k.help;
    previous = k.help;
  }
  return line + "\n";
}

void Viewer::apply() {
  if (!live_->apply(edited_, out_))
    out_ << settings_.prefix << "the edited scene does not build; still showing it as it was\n";
}

void Viewer::reload() {
  // The camera stays where the user took it, and time goes on.
  out_ << settings_.prefix << "reloading " << load_.sm.string() << "\n";
  const bool wasLoaded = live_->loaded(), hadErrors = live_->failure().hasErrors();
  if (live_->reload(out_)) {
    if (!wasLoaded) {  // the first scene: its camera and time start as at a start
      camera_ = FlyCamera(live_->scene().camera);
      sceneTime_ = 0.0;
    }
    if (hadErrors) out_ << settings_.prefix << "no errors now\n";
    edited_ = live_->scene();  // the panel's edits give way to the files
    editor_->loaded(edited_);
  } else {
    out_ << settings_.prefix
         << (wasLoaded ? "the files have errors; still showing the scene as it was\n"
                       : kWaitingForAFix);
  }
}

bool Viewer::frame(const ViewerInput& in) {
  if (panel_) panel_->newFrame();
  const float dt = static_cast<float>(in.now - last_);
  last_ = in.now;
  // While the panel takes the keyboard or the mouse, the viewer's controls do not see them.
  const bool keys = !(panelOpen_ && panel_->wantsKeyboard());
  const bool mouse = !(panelOpen_ && panel_->wantsMouse());

  // Each key pressed acts through its most particular row that its modifiers hold.
  std::array<bool, static_cast<size_t>(A::Count)> pressed{};
  int effectKey = -1;
  FlyInput fly;
  for (size_t k = 0; k < in.presses.size(); ++k) {
    // Tab is the panel's (ImGui's), which leaves it to a field being typed in.
    const KeyPress press = static_cast<Key>(k) == Key::Tab
                               ? KeyPress{panel_ && panelTogglePressed(), false, false}
                               : in.presses[k];
    const ViewerKey* pick = nullptr;
    for (const ViewerKey& row : kKeys) {
      if (static_cast<size_t>(row.key) != k || !bound(row.action)) continue;
      if (held(row.action)) {
        if (!in.down[k] || !keys || in.control) continue;
        const Axis& axis = kAxes[static_cast<size_t>(row.action)];
        fly.*axis.field += axis.sign;
      } else if (press.pressed && holds(press, row.mods) && (!pick || row.mods > pick->mods)) {
        pick = &row;
      }
    }
    if (pick && (keys || whileTyping(pick->action))) {
      pressed[static_cast<size_t>(pick->action)] = true;
      if (pick->action == A::Effect) effectKey = pick->effect;
    }
  }
  auto act = [&](A a) { return pressed[static_cast<size_t>(a)]; };
  // A drag turns by what the cursor moved while the button was down: not by a jump that came
  // with the press (a click where the cursor was not at the last frame).
  if (in.dragging && wasDragging_ && mouse) {
    fly.mouseDx = static_cast<float>(in.mouseDx);
    fly.mouseDy = static_cast<float>(in.mouseDy);
  }
  wasDragging_ = in.dragging;

  if (act(A::Panel)) panelOpen_ = !panelOpen_;
  if (act(A::Quit)) hooks_.quit();
  if (act(A::Pause)) paused_ = !paused_;
  if (act(A::Lights)) showLights_ = !showLights_;
  if (act(A::Effect) && live_ && live_->loaded()) chooseEffect(effectKey);
  if (live_ && hooks_.filesChanged && (hooks_.filesChanged(*live_, in.now) || act(A::Reload)))
    reload();

  const bool shown = live_ && live_->loaded();
  PanelActions actions;
  actions.effect = effect_;
  if (panelOpen_ && shown &&
      scenePanel(edited_, live_->renderer(), sceneTime_, editor_->unsaved(), actions)) {
    editor_->changed(edited_, panelHolding());
    apply();
  }
  if (actions.effectChosen) chooseEffect(actions.effect);
  if (shown) {
    actions.undo |= act(A::Undo);
    actions.redo |= act(A::Redo);
    actions.save |= act(A::Save);
    if (actions.undo && editor_->undo(edited_)) apply();
    if (actions.redo && editor_->redo(edited_)) apply();
    if (actions.save && editor_->save(out_) && hooks_.saved) hooks_.saved(edited_.smPath);
  }

  if (orbiting_ && (fly.forward != 0 || fly.right != 0 || fly.up != 0 || fly.turn != 0 ||
                    fly.tilt != 0 || fly.mouseDx != 0 || fly.mouseDy != 0)) {
    orbiting_ = false;
    out_ << settings_.prefix << "the camera was moved: the orbit stops\n";
  }
  camera_.update(fly, dt);
  if (!paused_) sceneTime_ += dt;
  // The turntable follows the scene's time, so P pauses it too.
  if (orbiting_ && shown)
    camera_ = FlyCamera(orbitCamera(live_->scene().camera, *settings_.orbit, sceneTime_));

  if (in.width <= 0 || in.height <= 0) {  // minimised
    if (panel_) panel_->render();         // every ImGui frame begun is ended
    return false;
  }
  hooks_.bindFramebuffer();
  if (shown) {
    const Camera camera = camera_.camera();
    const View view{camera_.view(),
                    projectionMatrix(camera, in.width, in.height),
                    camera_.position(),
                    sceneTime_,
                    in.width,
                    in.height,
                    camera.nearPlane,
                    camera.farPlane};
    const bool withEffect = effect_ >= 0 && static_cast<size_t>(effect_) < edited_.effects.size();
    std::string error;
    if (!drawFrame(live_->renderer(),
                   {&live_->effects(),
                    withEffect ? &edited_.effects[static_cast<size_t>(effect_)] : nullptr},
                   view, error)) {
      out_ << settings_.prefix << error << "; showing the scene without it\n";
      effect_ = -1;
      live_->renderer().draw(view);
    }
    if (showLights_)
      markers_.draw(view.projection * view.view,
                    lightMarkers(live_->scene(), sceneTime_, camera_.position()));
  } else {
    hooks_.clear(kClearColour.r, kClearColour.g, kClearColour.b);
  }
  if (panel_ && live_) {
    const Diagnostics& errors =
        live_->failure().hasErrors() ? live_->failure() : editor_->failure();
    if (errors.hasErrors()) {
      if (settings_.fixHint)
        errorOverlay(errors, shown, settings_.fixHint);
      else
        errorOverlay(errors, shown);
    }
  }
  if (panel_) panel_->render();
  ++frames_;
  if (act(A::Screenshot)) hooks_.screenshot(frames_, in.width, in.height);
  return true;
}

}  // namespace phong
