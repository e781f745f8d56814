#pragma once
// Renders a scene offscreen the way a3-headless does, for the snapshot and golden tests.

#include <string>

#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "image.h"
#include "offscreen_context.h"
#include "renderer.h"
#include "scene/scene_registry.h"
#include "view.h"

namespace a3::test {

struct Snapshot {
  render::Image image;
  render::View view;
  Geometry geometry;
};

/// The scene after `steps` steps of its own solver and step size, drawn at width × height.
/// Draws `geometry` as the scene views do (camera, floor) into a new picture.
/// With `options` as given (their referenceFloor is set from the camera).
inline Snapshot renderGeometry(const Geometry& geometry, const CameraSpec& camera, int width,
                               int height, render::DrawOptions options) {
  Snapshot s;
  app::OffscreenContext context(width, height);
  s.view = render::makeView(camera, width, height);
  s.geometry = geometry;
  options.referenceFloor = render::referenceFloorFor(camera);
  render::Renderer renderer;
  renderer.draw(s.geometry, s.view, options);
  s.image = context.image();
  return s;
}

inline Snapshot renderGeometry(const Geometry& geometry, const CameraSpec& camera, int width,
                               int height, bool wireframe) {
  render::DrawOptions options;
  options.wireframe = wireframe;
  return renderGeometry(geometry, camera, width, height, options);
}

/// The scene after `steps` steps of its own solver and step size, its geometry and camera.
struct SceneState {
  Geometry geometry;
  CameraSpec camera;
};
inline SceneState sceneAfter(const std::string& name, long steps) {
  Scene scene = findScene(name)->make(SceneOptions{});
  SceneState out;
  out.camera = scene.camera;
  Simulation sim(std::move(scene.system), findStepper(scene.solver)->make(), scene.stepSize);
  sim.advance(steps);
  sim.system().geometry(sim.system().state(), out.geometry);
  return out;
}

inline Snapshot renderScene(const std::string& name, long steps, int width, int height,
                            bool wireframe, double yawOffset = 0.0) {
  Scene scene = findScene(name)->make(SceneOptions{});
  CameraSpec camera = scene.camera;
  camera.yaw += yawOffset;
  Simulation sim(std::move(scene.system), findStepper(scene.solver)->make(), scene.stepSize);
  sim.advance(steps);
  Geometry geometry;
  sim.system().geometry(sim.system().state(), geometry);
  return renderGeometry(geometry, camera, width, height, wireframe);
}

/// Pixels whose largest channel difference exceeds `levels`.
inline long pixelsDiffering(const render::Image& a, const render::Image& b, int levels) {
  long count = 0;
  for (std::size_t p = 0; p + 3 < a.rgba.size(); p += 4) {
    int worst = 0;
    for (int c = 0; c < 3; ++c)
      worst = std::max(worst, std::abs(int(a.rgba[p + c]) - b.rgba[p + c]));
    if (worst > levels) ++count;
  }
  return count;
}

}  // namespace a3::test
