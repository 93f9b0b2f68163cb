// The GPU backend: filled in by the renderer.
namespace phong {}
