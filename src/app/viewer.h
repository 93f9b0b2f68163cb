// The viewer's frame, shared by `phong view` (a window) and the page (src/web/main.cpp): input,
// keys, the panel, save and undo, the camera, the scene, the light markers and the error box.
// What only one of them has (reading the files again, screenshots, quitting, the download of a
// save) comes in as hooks; the title and the buffer swap stay with the caller.
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <span>
#include <string>

#include "app/fly_camera.h"
#include "app/live_scene.h"
#include "app/scene_editor.h"
#include "gpu/markers.h"
#include "gpu/panel.h"
#include "gpu/window.h"
#include "scene/scene.h"

namespace phong {

// What a key does. Held: the fly camera moves and turns while the key is down (before Pause);
// pressed: once per press.
// clang-format off
enum class ViewerAction {
  Forward, Back, Left, Right, Down, Up, TurnLeft, TurnRight, TiltUp, TiltDown,
  Pause, Lights, Reload, Panel, Save, Undo, Redo, Screenshot, Quit, Effect,
  Count
};
// clang-format on

// The modifiers a key is bound with. A press with more of them still counts for a row that names
// fewer, unless another row of the same key names them (Ctrl+Shift+S saves; Ctrl+Shift+Z redoes).
// Held keys move the camera only while Ctrl is up.
enum class Mods { Plain, Ctrl, CtrlShift };

struct ViewerKey {
  Key key;
  Mods mods;
  ViewerAction action;
  const char* help;  // its words in the key list; rows that share them share one entry
  bool listed;       // in the key list printed at start (redo is left to the README)
  int effect = -1;   // Effect: F1 none (-1), F2 the first of Scene::effects, F3 the second...
};

// Every key of the viewer; one row binds one key.
std::span<const ViewerKey> viewerKeys();

// "Ctrl+Shift+Z", "F12", "arrows" (for any arrow key): how a row's help names its key.
std::string keyName(const ViewerKey& k);

// What only one platform has; an unset hook leaves its keys out (and out of the key list).
struct ViewerHooks {
  // Binds the framebuffer the frame is drawn into; clears it when there is no scene to draw.
  std::function<void()> bindFramebuffer;
  std::function<void(float r, float g, float b)> clear;
  // Asked every frame: whether a file of `live` changed, so that it is read again (also R).
  std::function<bool(const LiveScene& live, double now)> filesChanged;
  // F12, after the frame is drawn: its number (from 1) and size.
  std::function<void(int frame, int width, int height)> screenshot;
  // Esc.
  std::function<void()> quit;
  // After a save wrote the scene's SM file.
  std::function<void(const std::filesystem::path& sm)> saved;
};

struct ViewerSettings {
  std::string prefix;             // of every message: "phong view: "
  const char* fixHint = nullptr;  // the error box's "what brings the fix in" (null: its default)
  bool paused = false, showLights = false, panelOpen = false;
  std::optional<double> orbit;  // a turntable of this many seconds until the camera is moved
  double clockStart = 0;        // ViewerInput::now when the viewer starts
  std::string effect;           // --effect: the post effect shown at start (a name or ID)
};

// One frame's input, read from the platform's window (readInput) or made by a test.
struct ViewerInput {
  double now = 0;                                                   // seconds, from any start
  std::array<KeyPress, static_cast<size_t>(Key::Count)> presses{};  // since the last frame
  std::array<bool, static_cast<size_t>(Key::Count)> down{};
  bool control = false;  // either Ctrl key held
  bool dragging = false;
  double mouseDx = 0, mouseDy = 0;  // since the last frame
  int width = 0, height = 0;        // of the framebuffer drawn into (0: minimised)
};

// After Window::pollEvents.
ViewerInput readInput(Window& window);

// Said when a scene cannot be shown until its files change (after the prefix).
inline constexpr const char* kWaitingForAFix =
    "the scene has errors; waiting for a file to change\n";

class Viewer {
 public:
  // `panel` (may be null: no Tab, errors on `out` alone) must outlive the viewer.
  Viewer(ViewerSettings settings, ViewerHooks hooks, Panel* panel, MarkerPainter markers,
         std::ostream& out);

  // Shows `live` (loaded with `load`) from `time`, with its SM.txt camera; when it is not loaded,
  // its failure and nothing else until a reload succeeds or show is called again.
  void show(const LoadOptions& load, LiveScene live, double time);

  // The start-up line: the prefix, then the keys this platform has, and a line end.
  std::string keyList() const;

  // One frame: false when nothing was drawn (minimised).
  bool frame(const ViewerInput& in);

  int framesDrawn() const { return frames_; }
  double sceneTime() const { return sceneTime_; }
  bool paused() const { return paused_; }
  bool unsaved() const { return editor_ && editor_->unsaved(); }
  bool hasErrors() const { return live_ && live_->failure().hasErrors(); }
  const FlyCamera& camera() const { return camera_; }
  // The scene shown, with the panel's edits; nullptr while none is.
  const Scene* scene() const { return live_ && live_->loaded() ? &edited_ : nullptr; }
  // The post effect shown: an index into the scene's effects, or -1 for none.
  int effect() const { return effect_; }
  // Shows effect `index` of the scene's (-1: none), as F1, F2... do; says which.
  void chooseEffect(int index);
  // Writes the panel's edits into the SM file as Save does, without the saved hook; false when
  // that failed (the messages on the viewer's stream).
  bool saveEdits() { return !editor_ || editor_->save(out_); }

 private:
  bool bound(ViewerAction a) const;
  void apply();
  void reload();

  ViewerSettings settings_;
  ViewerHooks hooks_;
  Panel* panel_;
  MarkerPainter markers_;
  std::ostream& out_;
  LoadOptions load_;
  std::optional<LiveScene> live_;
  std::optional<SceneEditor> editor_;
  Scene edited_;  // what the panel changes; shown each frame it changes
  FlyCamera camera_{Camera{}};
  double sceneTime_ = 0;
  double last_;
  bool paused_, showLights_, panelOpen_, orbiting_;
  bool wasDragging_ = false;  // the mouse button, at the last frame
  int frames_ = 0;
  int effect_ = -1;
};

}  // namespace phong
