#pragma once
// The Dear ImGui panel beside the scene: what it shows (PanelModel, read each frame from the
// front end) and what the user asked of it (PanelActions, which the front end carries out
// through the same functions as its keys). Its widgets only: no GL, no GLUT.

#include <optional>
#include <string>
#include <vector>

#include "a3/preconditioner.h"
#include "a3/simulation.h"
#include "options.h"
#include "panel_layout.h"
#include "plot.h"
#include "stage_times.h"

namespace a3::app {

/// The camera presets of the panel: the scene's own, and three views around its target.
enum class CameraView { kScene, kFront, kSide, kTop };

/// What the panel shows this frame.
struct PanelModel {
  const Simulation* sim = nullptr;
  const Options* opts = nullptr;  ///< solver, h, tolerance, preconditioner, the scene's spec
  long sceneIndex = -1;           ///< the registered scene running, or -1 (a scene file)
  bool paused = false;
  bool wireframe = false, checker = false, trail = false, shadows = true, antialias = true;
  unsigned overlays = 0;  ///< the debug overlays shown (a3::Overlay bits)
  bool plotOn = true;
  unsigned springKinds = 0;
  std::vector<std::string> status;   ///< the HUD's status lines
  std::string alert, notice;         ///< red, then routine
  std::vector<std::string> earlier;  ///< the notices before, newest first (dimmed)
  std::vector<render::PlotCurve> plot;
  double plotSeconds = 10.0;
  const StageTimes* timings = nullptr;  ///< none in headless pictures (they stay reproducible)
  const std::vector<std::string>* help = nullptr;  ///< the keys, "key\twhat it does"
  bool helpOpen = false;                           ///< the `h` key opens them
  bool interactive = true;  ///< false: a picture (no keys to press, nothing to click)
};

/// What the user asked for this frame; the front end does it as its keys would.
struct PanelActions {
  std::optional<std::size_t> scene;  ///< load this registered scene (what `t` does, chosen)
  std::optional<char> solver;        ///< keys 1-7
  std::optional<double> stepSize;    ///< [ and ], or a typed h
  std::optional<double> tolerance;   ///< RK45's --tol
  std::optional<int> substeps;       ///< XPBD's --substeps
  std::optional<Preconditioner> preconditioner;  ///< implicit Euler's
  std::optional<SceneSpec> rebuild;              ///< the scene again from these parameters
  std::vector<unsigned char> keys;               ///< toggles and commands as the key that does them
  std::optional<unsigned> springKinds;
  std::optional<bool> shadows, antialias;
  std::optional<CameraView> camera;
  bool hide = false;  ///< hide the panel (Tab)
};

/// The panel's state kept between frames: the scene's parameters being edited.
struct PanelEdits {
  SceneSpec spec;         ///< a copy of the running scene's, edited by the panel
  long generation = -1;   ///< the scene load it was copied from
  bool helpOpen = false;  ///< the keys' section as the `h` key last left it
};

/// Lays out the panel (a fixed column at the left, panelWidth wide, the full height) in the
/// current ImGui frame; `edits` is refreshed from the model when `generation` changes.
void drawPanel(const PanelModel& model, long generation, PanelEdits& edits, PanelActions& out);

/// A scripted input of the window's --keys that goes through the panel's actions instead of a
/// key: scene=NAME, solver=LETTER, grid=N (a cloth's grid, restarting it). Fills `out` from
/// the running scene's spec (nullptr: only the token's form is checked), or returns why the
/// token is not one.
std::optional<std::string> panelAction(const std::string& token, const SceneSpec* spec,
                                       PanelActions& out);

}  // namespace a3::app
