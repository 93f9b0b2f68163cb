// The fly camera's input from a window's keys and mouse, for `phong view` and the page.
#pragma once

#include "app/fly_camera.h"
#include "gpu/window.h"

namespace phong {

// `keys`, `mouse`: whether the viewer's controls have them this frame (not the panel). Takes
// the mouse's movement since the last call either way.
inline FlyInput flyInput(Window& w, bool keys, bool mouse) {
  auto axis = [&](Key plus, Key minus) {
    return (w.isDown(plus) ? 1.0f : 0.0f) - (w.isDown(minus) ? 1.0f : 0.0f);
  };
  FlyInput in;
  if (keys) {
    in.forward = axis(Key::W, Key::S);
    in.right = axis(Key::D, Key::A);
    in.up = axis(Key::E, Key::Q);
    in.turn = axis(Key::Right, Key::Left);
    in.tilt = axis(Key::Up, Key::Down);
  }
  double mx = 0, my = 0;
  w.mouseDelta(mx, my);
  if (w.mouseDragging() && mouse) {
    in.mouseDx = static_cast<float>(mx);
    in.mouseDy = static_cast<float>(my);
  }
  return in;
}

}  // namespace phong
