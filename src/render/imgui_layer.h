#pragma once
// Dear ImGui over the current GL context with its OpenGL2 backend (legacy GL only: it runs on
// libGL in the window and on OSMesa headless). The front end gives the display size and the
// frame's time; input, if any, reaches ImGui through the front end's own backend. No GLUT here.

namespace a3::render {

class ImguiLayer {
 public:
  /// Makes ImGui's context and the OpenGL2 backend's objects in the current GL context.
  ImguiLayer();
  ~ImguiLayer();
  ImguiLayer(const ImguiLayer&) = delete;
  ImguiLayer& operator=(const ImguiLayer&) = delete;

  /// Starts a frame of width × height pixels, dt seconds after the last, with ImGui's default
  /// font and sizes scaled by `scale` (the font atlas is rebuilt when the scale changes).
  void newFrame(int width, int height, double dt, float scale);
  /// Ends the frame and draws it over what the framebuffer holds.
  void render();
  /// Ends the frame without drawing it (a first frame, which lays out the windows).
  void discard();

 private:
  void setScale(float scale);
  float scale_ = 0;
};

}  // namespace a3::render
