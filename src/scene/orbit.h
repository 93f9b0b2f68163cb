// The turntable: a camera taken once around its TARGET in a period, at its distance and height.
#pragma once

#include "scene/scene.h"

namespace phong {

// `camera` turned about the vertical line through its target by 360 degrees * t / period
// (counter-clockwise seen from above: +X goes to -Z first); its height, its distance from that
// line, and where it looks relative to the target stay. `period` > 0, seconds.
Camera orbitCamera(const Camera& camera, double period, double t);

}  // namespace phong
