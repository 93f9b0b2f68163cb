// Instructions per frame, counted by callgrind: deterministic where the frame time of a shared
// machine is not. Draws SCENE (default, default-unlit, sphere with LIGHTS point lights, 0:
// unlit, or lanterns with LIGHTS lights, 4: unranged, else ranged) at 960x720, two frames to warm up, then FRAMES frames with callgrind's
// instrumentation on: every thread's instructions in them, llvmpipe's included.
// Run under valgrind --tool=callgrind --instr-atstart=no --smc-check=all (the JIT writes code);
// bench/render_instructions.sh does, and prints the ratios.
#include <valgrind/callgrind.h>

#include <cstdlib>
#include <iostream>
#include <string>

#include "gpu/context.h"
#include "gpu/pixels.h"
#include "gpu/renderer.h"
#include "render_scenes.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: " << argv[0] << " default|default-unlit|sphere|lanterns LIGHTS FRAMES\n";
    return 2;
  }
  const std::string which = argv[1];
  const int lights = std::atoi(argv[2]), frames = std::atoi(argv[3]);
  phong::Scene scene = which == "sphere"     ? phong_bench::sphereWithLights(lights)
                       : which == "lanterns" ? phong_bench::lanternsWith(lights, lights > 4)
                                             : phong_bench::defaultScene();
  if (which == "default-unlit") phong_bench::makeUnlit(scene);

  std::string error;
  std::optional<phong::GlContext> ctx =
      phong::GlContext::createHeadless(phong_bench::kWidth, phong_bench::kHeight, error);
  if (!ctx) {
    std::cerr << error << "\n";
    return 1;
  }
  phong::Diagnostics d;
  std::optional<phong::Renderer> r = phong::Renderer::create(scene, d);
  if (!r) {
    std::cerr << phong::format(d);
    return 1;
  }
  double t = 0;
  auto frame = [&] {
    r->draw(phong::View::of(scene.camera, t, phong_bench::kWidth, phong_bench::kHeight));
    (void)phong::readFramebuffer(1, 1);  // waits for the frame to finish
    t += 1.0 / 60.0;
  };
  // Shaders are compiled at their first draw.
  frame();
  frame();
  CALLGRIND_START_INSTRUMENTATION;
  CALLGRIND_ZERO_STATS;
  for (int i = 0; i < frames; ++i) frame();
  CALLGRIND_STOP_INSTRUMENTATION;
  return 0;
}
