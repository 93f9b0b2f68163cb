// render --frames: draws a sequence, reading each frame back while the next draws, and hands
// the frames to a sink that writes them on other threads.
#pragma once

#include <optional>
#include <string>

#include "app/frame_sink.h"
#include "app/render_cmd.h"
#include "gpu/post_effects.h"

namespace phong {

// The camera of the frame at `t`: the scene's, or with --orbit turned about its target.
Camera cameraAt(const Scene& scene, std::optional<double> orbit, double t);

// After a frame is drawn: with `stats` prints per object the pixels it shows; when no object
// shows a pixel and `warnEmpty` is set, warns once why (naming `name`) and clears it.
void reportFrame(Renderer& renderer, const Scene& scene, const Camera& camera, double t, Size size,
                 const Pixels& pixels, const std::string& name, bool stats, bool& warnEmpty);

struct FrameSequence {
  FrameRange frames;
  Size size;
  std::optional<double> orbit;  // seconds per turn
  bool stats = false;
  std::string name;  // what the frames are written to, for the empty-frame warning
  EffectChoice effect;
};

// 128 + SIGINT: the sequence was stopped by Ctrl-C (or SIGTERM); the sink is left unfinished.
constexpr int kInterrupted = 130;
// From here on Ctrl-C and SIGTERM stop drawFrames between frames instead of ending the process.
void catchInterrupts();

// Draws every frame into `sink` and finishes it; kOk, kUsage after printing why writing failed,
// or kInterrupted.
int drawFrames(Renderer& renderer, const Scene& scene, const FrameSequence& sequence,
               FrameSink& sink);

}  // namespace phong
