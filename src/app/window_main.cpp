// a3: the interactive window (freeglut). The simulation runs in real time; keys and the mouse
// drive the camera, the systems and the swing. Scripted runs (--keys, --quit-after,
// --screenshot) let tests drive the window under Xvfb.

#include <GL/freeglut.h>
#include <backends/imgui_impl_glut.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "a3/mechanical_system.h"
#include "arguments.h"
#include "forces/mouse_spring.h"
#include "frame_clock.h"
#include "hud.h"
#include "hud_status.h"
#include "image.h"
#include "imgui_layer.h"
#include "options.h"
#include "output_file.h"
#include "overlay_legend.h"
#include "panel.h"
#include "picture_state.h"
#include "renderer.h"
#include "scene/printable.h"
#include "scene/scene_builder.h"
#include "scene/scene_registry.h"
#include "simple_lesson.h"
#include "stage_times.h"
#include "steppers/small_steps.h"
#include "surface_uv.h"
#include "system/overlays.h"
#include "view_options.h"

namespace {

using Clock = std::chrono::steady_clock;

constexpr double kMaxFrameTime = 0.1;       // simulated seconds one frame may cover at most
constexpr double kStepBudget = 0.030;       // wall seconds of stepping per frame before giving up
constexpr double kGrabRadius = 25.0;        // pixels: how close to a particle a grab must start
constexpr double kGrabOmega = 50.0;         // rad/s: the mouse spring's k = ω² m of the particle
constexpr double kNoticeSeconds = 6.0;      // how long a notice (solver switched, ...) stays up
constexpr unsigned kFrameTimerMs = 100;     // a frame at least this often, even without display
constexpr std::size_t kEarlierNotices = 3;  // notices the panel keeps below the current one

/// The options only the window has: scripted runs.
struct WindowOptions {
  std::string keys;             ///< keys fed one per frame, e.g. "t t s w"
  long quitAfter = -1;          ///< frames to run before quitting, or -1
  std::string screenshot;       ///< PNG of the last frame, written when quitting
  std::string quitAfterArg;     ///< --quit-after as given, read by checkBeforeOpening
  bool quitAfterGiven = false;  ///< --quit-after was on the command line
};

const char* const kHint =
    "Tab panel  h help  t system  1-7 solver  [ ] step  s swing  d wind  w wire  k springs  c "
    "checker  l trail  e plot  x n f v overlays  r reset  space pause";

// A tab separates a key from what it does (the HUD aligns the second column).
const std::vector<std::string> kHelp = {
    "keys",
    "  Tab\tshow / hide the panel (scene, solver, parameters, view, timings)",
    "  t\tnext system (every registered scene, in turn)",
    "  1 - 7\tsolver e, t, r, i, a, v, x from the current state on",
    "  [  ]\thalve / double the step size h",
    "  s\tstart / stop swinging the pinned particles",
    "  d\twind on / off (the scene's breeze, or a default one)",
    "  arrows\tmove the sphere (page up / down: up and down)",
    "  w\twireframe (springs by kind) / smooth-shaded cloth",
    "  k\twireframe: all springs, structural, shear or flex alone",
    "  c\tchecker texture on the cloth (shows stretch and shear)",
    "  l\ttrail of one particle (the simple system's is always on)",
    "  e\tenergy plot (and the simple system's radius) on / off",
    "  x\toverlay: the cloth coloured by strain (legend in the HUD)",
    "  n\toverlay: contact points and their normals",
    "  f\toverlay: the rigid constraints' forces as arrows",
    "  v\toverlay: the velocities as arrows",
    "  r\treset the current system (also after a divergence)",
    "  space\tpause / run",
    "  .\tone step while paused",
    "  p\tsave a PNG screenshot in the current directory",
    "  h\tthis help",
    "  q, Esc\tquit",
    "mouse",
    "  left drag\torbit the camera",
    "  wheel, right drag\tzoom",
    "  shift + left drag\tpull a particle with a spring",
    "springs: white structural, green shear, blue flex (wide, beneath); orange: --show-springs",
};

/// The help overlay's text for --help: its two columns aligned with spaces.
std::string keysFooter() {
  std::size_t width = 0;
  for (const std::string& line : kHelp)
    if (line.find('\t') != std::string::npos) width = std::max(width, line.find('\t'));
  std::string out = "In the window (h shows this there too):\n";
  for (const std::string& line : kHelp) {
    const std::size_t tab = line.find('\t');
    out += tab == std::string::npos
               ? line
               : line.substr(0, tab) + std::string(width + 2 - tab, ' ') + line.substr(tab + 1);
    out += '\n';
  }
  return out;
}

/// One input of --keys: a key, or a panel action (scene=NAME, ...) as the panel would ask it.
struct ScriptedInput {
  unsigned char key = 0;
  std::string action;  ///< a panel action's token, or empty for a key
};

/// A key from --keys: one character, or space / esc / dot / tab by name.
bool parseKeyToken(const std::string& token, unsigned char& key) {
  if (token == "space")
    key = ' ';
  else if (token == "tab")
    key = '\t';
  else if (token == "esc")
    key = 27;
  else if (token == "dot")
    key = '.';
  else if (token.size() == 1)
    key = static_cast<unsigned char>(token[0]);
  else
    return false;
  return true;
}

class Window {
 public:
  Window(a3::app::Options opts, a3::app::ViewOptions view, WindowOptions script,
         std::vector<ScriptedInput> keys)
      : opts_(std::move(opts)), view_(view), script_(std::move(script)), keys_(std::move(keys)) {
    width_ = opts_.imageWidth;
    height_ = opts_.imageHeight;
    chosenSolver_ = opts_.solver;
    chosenStep_ = opts_.stepGiven ? opts_.h : 0.0;
    wireframe_ = view_.wireframe;
    checker_ = view_.checker;
    springKinds_ = view_.springKinds;
    antialias_ = !view_.noAntialias;
    overlays_ = view_.overlays;
    picture_ = a3::app::PictureState(view_.trail);
    panelShown_ = !view_.noPanel;
    imgui_ = std::make_unique<a3::render::ImguiLayer>();
    ImGui_ImplGLUT_Init();  // input only: the frame's size and time come from here
    const auto& all = a3::scenes();
    for (std::size_t k = 0; k < all.size(); ++k)
      if (all[k].name == opts_.system) sceneIndex_ = k;
    // The handout's command line, a solver and a step without a scene, is its experiment: it
    // runs as asked, with a warning. One that names a scene asks for that scene, and gets it
    // with a solver that holds it, as `t` does.
    if (auto why = a3::app::unsuitable(opts_.solver, opts_.h, opts_.spec)) {
      if (opts_.sceneNamed)
        useOwnSolver(*why);
      else
        notify(*why + ", expect a blow-up; " + ownSolver() + " holds it");
    }
    load();
  }

  ~Window() { ImGui_ImplGLUT_Shutdown(); }
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  int exitStatus() const { return exitStatus_; }

  void display() {
    if (finished_) return;  // glutLeaveMainLoop ends the loop only after this round
    displayed_ = true;
    if (nextKey_ < keys_.size()) scripted(keys_[nextKey_++]);
    if (!paused_)
      advance();
    else
      last_ = Clock::now();
    // A scripted run tells a script that it diverged (exit 3, the message on stderr), even if
    // the keys went on after it.
    if (sim_->divergence() && !divergence_) divergence_ = *sim_->divergence();
    draw();
    stages_.endFrame();
    ++frame_;
    if (script_.quitAfter >= 0 && frame_ >= script_.quitAfter) quit_ = true;
    if (screenshotRequested_) {
      screenshotRequested_ = false;
      if (!saveScreenshot(nextScreenshotName())) exitStatus_ = 2;  // said on stderr
    }
    if (quit_) {
      if (!script_.screenshot.empty() && !saveScreenshot(script_.screenshot)) exitStatus_ = 2;
      const bool scripted = script_.quitAfter >= 0 || !keys_.empty();
      if (scripted && divergence_) {
        std::fprintf(stderr, "a3: %s (solver %c)\n", divergence_->c_str(), opts_.solver);
        exitStatus_ = 3;
      }
      finished_ = true;
      glutLeaveMainLoop();
      return;
    }
    glutSwapBuffers();
  }

  /// Whether display ran since the last call (see the frame timer in setCallbacks).
  bool displayedSinceLastAsked() {
    const bool d = displayed_;
    displayed_ = false;
    return d;
  }

  void reshape(int w, int h) {
    width_ = std::max(w, 1);
    height_ = std::max(h, 1);
  }

  /// A key from GLUT: the panel's when it is typing into a field, else the window's.
  /// (ImGui hears every release, so that no key stays down in it while the panel is hidden.)
  void typed(unsigned char k, int x, int y, bool down) {
    if (!down) return ImGui_ImplGLUT_KeyboardUpFunc(k, x, y);
    if (panelShown_) {
      ImGui_ImplGLUT_KeyboardFunc(k, x, y);
      if (ImGui::GetIO().WantTextInput) return;
    }
    key(k);
  }

  void typedSpecial(int k, int x, int y, bool down) {
    if (!down) return ImGui_ImplGLUT_SpecialUpFunc(k, x, y);
    if (panelShown_) {
      ImGui_ImplGLUT_SpecialFunc(k, x, y);
      if (ImGui::GetIO().WantTextInput) return;
    }
    special(k);
  }

  void key(unsigned char k) {
    a3::MechanicalSystem* mech = mechanical();
    switch (k) {
      case 't':
        chooseScene((sceneIndex_ + 1) % a3::scenes().size());
        break;
      case '\t':
        panelShown_ = !panelShown_;
        break;
      case '[':
      case ']':
        changeStep(k == '[' ? 0.5 : 2.0);
        break;
      case 's':
        toggleSwing(mech);
        break;
      case 'w':
        wireframe_ = !wireframe_;
        break;
      case 'c':
        toggleChecker();
        break;
      case 'k':
        springKinds_ = a3::app::nextSpringKinds(springKinds_);
        notify("wireframe shows " + a3::app::springKindsName(springKinds_) + " springs" +
               (wireframe_ ? "" : " (w: wireframe)"));
        break;
      case 'l':
        picture_.toggleTrail();
        picture_.reset(sim_->system());
        break;
      case 'e':
        plot_ = !plot_;
        break;
      case 'r':
        resetScene();
        break;
      case ' ':
        paused_ = !paused_;
        pausedByDivergence_ = false;
        frames_.clear();
        break;
      case '.':
        if (paused_ && !sim_->divergence()) {
          sim_->step();
          picture_.record(sim_->system());
        }
        break;
      case 'h':
        help_ = !help_;
        break;
      case 'p':
        screenshotRequested_ = true;
        break;
      case 'q':
      case 27:
        quit_ = true;
        break;
      case 'd':
        if (!mech)
          notify(sceneName() + " has no wind: its particles have no masses and forces");
        else
          notify(std::string("wind ") +
                 (a3::toggleWind(sim_->system(), opts_.spec) ? "on" : "off"));
        break;
      default:
        overlayOrSolverKey(k);
        break;
    }
    glutPostRedisplay();
  }

  /// The `c` key: the checker on the cloth, and why nothing changes on a scene without one.
  void toggleChecker() {
    checker_ = !checker_;
    if (!a3::app::surfaceCoordinates(sim_->system()))
      notify(sceneName() + " has no cloth surface to texture (checker " +
             (checker_ ? "on" : "off") + " for the scenes that have one)");
  }

  /// The `r` key: the scene from its start, running again after a divergence.
  void resetScene() {
    endDrag();
    sim_->reset();
    picture_.reset(sim_->system());
    if (pausedByDivergence_) paused_ = pausedByDivergence_ = false;
    debt_ = 0;
  }

  /// An overlay's key (x n f v) toggles it; keys 1-9 choose the solver of that row.
  void overlayOrSolverKey(unsigned char k) {
    if (const unsigned o = a3::app::overlayForKey(k)) {
      overlays_ ^= o;
      notify(std::string("overlay ") + a3::app::overlayName(o) + (overlays_ & o ? " on" : " off"));
      return;
    }
    if (k >= '1' && k <= '9' && std::size_t(k - '1') < a3::steppers().size())
      chooseSolver(a3::steppers()[k - '1'].letter);
  }

  /// The `s` key: the pins start swinging, or stop at the end of the swing's period.
  void toggleSwing(a3::MechanicalSystem* mech) {
    if (!mech || mech->pins().empty())
      return notify(sceneName() + " has no pinned particles to swing");
    mech->swing().toggle(mech->time());
    // Still swinging far in the future: it started; else its stop is pending.
    notify(mech->swing().activeAt(mech->time() + 1e9) ? "swing on"
                                                      : "swing stops at the end of its period");
  }

  /// The arrow keys move the scene's sphere in the floor's plane, left/right and away/towards
  /// as the camera sees it; page up/down move it up and down.
  void special(int key) {
    const double step = 0.05;
    const double yaw = camera_.yaw * 3.14159265358979323846 / 180.0;
    const Eigen::Vector3d eyeToTarget = camera_.target - a3::render::orbitEye(camera_);
    Eigen::Vector3d away(eyeToTarget.x(), 0, eyeToTarget.z());
    away = away.norm() > 0 ? Eigen::Vector3d(away.normalized())
                           : Eigen::Vector3d(-std::sin(yaw), 0, -std::cos(yaw));
    const Eigen::Vector3d right = away.cross(Eigen::Vector3d::UnitY());
    Eigen::Vector3d delta = Eigen::Vector3d::Zero();
    switch (key) {
      case GLUT_KEY_LEFT:
        delta = -step * right;
        break;
      case GLUT_KEY_RIGHT:
        delta = step * right;
        break;
      case GLUT_KEY_UP:
        delta = step * away;
        break;
      case GLUT_KEY_DOWN:
        delta = -step * away;
        break;
      case GLUT_KEY_PAGE_UP:
        delta = step * Eigen::Vector3d::UnitY();
        break;
      case GLUT_KEY_PAGE_DOWN:
        delta = -step * Eigen::Vector3d::UnitY();
        break;
      default:
        return;
    }
    a3::moveSphere(sim_->system(), delta);
    sim_->restartEnergyCheck();  // the moved sphere may push the cloth: work no scene source did
    glutPostRedisplay();
  }

  void mouse(int button, int state, int x, int y) {
    // The panel has what starts over it, and hears every release (a slider let go of over the
    // scene); the scene has what starts over it, in its own coordinates.
    if (state == GLUT_UP || (panelShown_ && drag_ == Drag::kNone && x < panelLeft())) {
      if (button == 3 || button == 4) {
        if (state == GLUT_DOWN) ImGui_ImplGLUT_MouseWheelFunc(0, button == 3 ? 1 : -1, x, y);
      } else {
        ImGui_ImplGLUT_MouseFunc(button, state, x, y);
      }
      if (state == GLUT_DOWN) return;
    }
    x -= panelLeft();
    if (state == GLUT_UP) {
      endDrag();
      drag_ = Drag::kNone;
      return;
    }
    lastX_ = x;
    lastY_ = y;
    if (button == 3 || button == 4) {  // freeglut reports the wheel as buttons 3 and 4
      camera_.distance = std::clamp(camera_.distance * (button == 3 ? 0.9 : 1.0 / 0.9), 0.3, 200.0);
      camera_.pitch = std::max(camera_.pitch, lowestPitch());
      return;
    }
    if (button == GLUT_LEFT_BUTTON && (glutGetModifiers() & GLUT_ACTIVE_SHIFT)) {
      drag_ = beginGrab(x, y) ? Drag::kGrab : Drag::kNone;
      return;
    }
    drag_ = button == GLUT_LEFT_BUTTON    ? Drag::kOrbit
            : button == GLUT_RIGHT_BUTTON ? Drag::kZoom
                                          : Drag::kNone;
  }

  /// The mouse moved with no button down: the panel's hover.
  void passiveMotion(int x, int y) {
    if (panelShown_) ImGui_ImplGLUT_MotionFunc(x, y);
  }

  void motion(int x, int y) {
    if (panelShown_) ImGui_ImplGLUT_MotionFunc(x, y);
    if (drag_ == Drag::kNone) return;
    x -= panelLeft();
    const int dx = x - lastX_, dy = y - lastY_;
    lastX_ = x;
    lastY_ = y;
    switch (drag_) {
      case Drag::kOrbit:
        camera_.yaw -= 0.4 * dx;
        camera_.pitch = std::clamp(camera_.pitch + 0.4 * dy, lowestPitch(), 89.0);
        break;
      case Drag::kZoom:
        camera_.distance = std::clamp(camera_.distance * std::exp(0.01 * dy), 0.3, 200.0);
        camera_.pitch = std::max(camera_.pitch, lowestPitch());
        break;
      case Drag::kGrab:
        moveGrab(x, y);
        break;
      case Drag::kNone:
        break;
    }
    glutPostRedisplay();
  }

 private:
  enum class Drag { kNone, kOrbit, kZoom, kGrab };

  /// The orbit may not take the eye under the floor (the scene's, or the reference one).
  double lowestPitch() const {
    const double floorY =
        geometry_.floorHeight ? *geometry_.floorHeight : a3::render::referenceFloorFor(camera_);
    return std::min(89.0, a3::render::lowestPitch(camera_, floorY));
  }

  a3::MechanicalSystem* mechanical() { return sim_->system().mechanical(); }
  /// "the simple system", "cloth": how notices name the current scene.
  std::string sceneName() const {
    const std::string name = a3::printable(opts_.spec.name, 60);
    return name.empty() ? "this scene" : name == "simple" ? "the simple system" : name;
  }

  /// The scene of sceneIndex_ with the solver and step the user chose, unless that solver
  /// cannot run it or is known to explode on it: then with the scene's own, and a notice.
  void enterScene() {
    rememberNotice();
    notice_.clear();
    opts_.solver = chosenSolver_;
    opts_.stepGiven = chosenStep_ > 0;
    if (opts_.stepGiven) opts_.h = chosenStep_;
    a3::app::selectScene(opts_, a3::scenes()[sceneIndex_]);
    if (auto why = a3::app::unsuitable(opts_.solver, opts_.h, opts_.spec)) useOwnSolver(*why);
    load();
  }

  /// "its own solver r at h = 0.01", or "its own step h = 0.005" where the solver is its own.
  std::string ownSolver() const {
    char buf[96];
    if (opts_.spec.solver == opts_.solver)
      std::snprintf(buf, sizeof buf, "its own step h = %g", opts_.spec.stepSize);
    else
      std::snprintf(buf, sizeof buf, "its own solver %c at h = %g", opts_.spec.solver,
                    opts_.spec.stepSize);
    return buf;
  }

  /// The scene's own solver and step instead of the chosen ones, which `why` it cannot take.
  void useOwnSolver(const std::string& why) {
    const bool sameSolver = opts_.solver == opts_.spec.solver;
    opts_.solver = opts_.spec.solver;
    opts_.h = opts_.spec.stepSize;
    notify(why + (sameSolver ? ": its own step instead, " : ": switched to its own solver ") +
           solverLabel() + (sameSolver ? " ([ ] change h)" : " (keys 1-7 choose)"));
  }

  /// Keys 1-7: solver `letter` from the current state on (and for the scenes `t` reaches).
  void chooseSolver(char letter) {
    const a3::StepperInfo* info = a3::findStepper(letter);
    const bool cannot = (info->mechanicalOnly && !mechanical()) ||
                        (!info->rigidConstraints && opts_.spec.hasRigidConstraints());
    if (cannot) {
      notify(*a3::app::unsuitable(letter, opts_.h, opts_.spec));
      return;
    }
    chosenSolver_ = opts_.solver = letter;
    if (!opts_.stepGiven) opts_.h = a3::app::defaultStep(opts_.spec, *info);
    sim_->setStepper(a3::app::makeStepper(opts_));
    sim_->setStepSize(opts_.h);
    const auto why = a3::app::unsuitable(letter, opts_.h, opts_.spec);
    notify("solver " + solverLabel() + (why ? ": " + *why + ", expect a blow-up" : ""));
  }

  /// Keys [ and ]: h times `factor` from now on.
  void changeStep(double factor) { setStep(opts_.h * factor); }

  /// Step h from now on (keys [ and ], the panel's h).
  void setStep(double h) {
    if (!(h >= 1e-7 && h <= 1.0)) {
      notify("step size stays within 1e-7 .. 1 s");
      return;
    }
    opts_.h = chosenStep_ = h;
    opts_.stepGiven = true;
    sim_->setStepSize(h);
    debt_ = 0;
    const auto why = a3::app::unsuitable(opts_.solver, h, opts_.spec);
    char buf[64];
    std::snprintf(buf, sizeof buf, "h = %g", h);
    notify(buf + (why ? ": " + *why + ", expect a blow-up" : std::string()));
  }

  std::string solverLabel() const {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%c (%s) at h = %g", opts_.solver,
                  std::string(a3::findStepper(opts_.solver)->name).c_str(), opts_.h);
    return buf;
  }

  /// The current notice joins the earlier ones the panel keeps below it.
  void rememberNotice() {
    if (!notice_.empty()) earlier_.insert(earlier_.begin(), notice_);
    if (earlier_.size() > kEarlierNotices) earlier_.pop_back();
  }

  void notify(std::string text) {
    std::printf("a3: %s\n", text.c_str());
    std::fflush(stdout);
    rememberNotice();
    notice_ = std::move(text);
    noticeUntil_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(kNoticeSeconds));
  }

  void load() {
    // A scene this solver cannot step (implicit Euler on the simple system) is passed over:
    // the next one in turn is loaded instead. The first scene was checked before the window
    // opened, so one of them can always be stepped.
    for (std::size_t tried = 0;; ++tried) {
      try {
        sim_ = std::make_unique<a3::Simulation>(a3::app::makeSimulation(opts_, &camera_));
        break;
      } catch (const std::invalid_argument&) {
        if (tried + 1 >= a3::scenes().size()) throw;
        sceneIndex_ = (sceneIndex_ + 1) % a3::scenes().size();
        a3::app::selectScene(opts_, a3::scenes()[sceneIndex_]);
      }
    }
    sceneCamera_ = camera_;
    started();
  }

  /// A new simulation runs: the picture, the clocks and the panel start again with it.
  void started() {
    highlight_ = view_.showSprings < sim_->system().particleCount() ? view_.showSprings : -1;
    picture_.reset(sim_->system());
    frames_.clear();
    paused_ = pausedByDivergence_ = false;
    debt_ = 0;
    last_ = Clock::now();
    sim_->setStageListener(&stages_);
    ++generation_;  // the panel's parameters are copied again from the new scene
  }

  /// The panel's parameters: the scene built again from `spec`, with the same solver, step,
  /// camera and view; the running one stays when `spec` cannot be built.
  void restartWith(a3::SceneSpec spec) {
    endDrag();
    a3::app::Options next = opts_;
    next.spec = std::move(spec);
    a3::CameraSpec ignored;
    try {
      sim_ = std::make_unique<a3::Simulation>(a3::app::makeSimulation(next, &ignored));
    } catch (const std::invalid_argument& e) {
      notify(std::string("the scene cannot be built so: ") + e.what());
      ++generation_;  // the panel shows the running scene's parameters again
      return;
    }
    opts_ = std::move(next);
    started();
    const auto why = a3::app::unsuitable(opts_.solver, opts_.h, opts_.spec);
    notify("scene restarted with the panel's parameters" +
           (why ? ": " + *why + ", expect a blow-up" : std::string()));
  }

  /// A registered scene, chosen (the panel) or the next (`t`).
  void chooseScene(std::size_t index) {
    endDrag();
    sceneIndex_ = index;
    enterScene();
  }

  /// The panel's tolerance, preconditioner and substeps: the solver made again with them.
  void setSolverOptions(const a3::app::PanelActions& a) {
    if (a.substeps) {
      if (*a.substeps < 1 || *a.substeps > 1000) {
        notify("the substeps stay from 1 to 1000");
        return;
      }
      opts_.substeps = *a.substeps;
    }
    if (a.tolerance) {
      if (!(*a.tolerance > 0 && *a.tolerance < 1)) {
        notify("the tolerance stays between 0 and 1");
        return;
      }
      opts_.tol = *a.tolerance;
    }
    if (a.preconditioner) opts_.preconditioner = *a.preconditioner;
    sim_->setStepper(a3::app::makeStepper(opts_));
    char buf[128];
    std::snprintf(
        buf, sizeof buf, "tolerance %g, preconditioner %s, %d substeps of x (solver %s)", opts_.tol,
        std::string(a3::toString(opts_.preconditioner.value_or(opts_.spec.preconditioner))).c_str(),
        opts_.substeps > 0 ? opts_.substeps : a3::SmallSteps::kDefaultSubsteps,
        solverLabel().c_str());
    notify(buf);
  }

  /// The camera's presets: the scene's own, or front, side and top views of its target.
  void setCameraView(a3::app::CameraView v) {
    const double yaw = sceneCamera_.yaw;
    camera_ = sceneCamera_;
    if (v == a3::app::CameraView::kFront) camera_.yaw = 0, camera_.pitch = 10;
    if (v == a3::app::CameraView::kSide) camera_.yaw = yaw + 90, camera_.pitch = 10;
    if (v == a3::app::CameraView::kTop) camera_.pitch = 89;
    camera_.pitch = std::max(camera_.pitch, lowestPitch());
  }

  /// What the panel asked for, through the functions the keys call.
  void apply(a3::app::PanelActions& a) {
    if (a.scene) chooseScene(*a.scene);
    if (a.solver) chooseSolver(*a.solver);
    if (a.stepSize) setStep(*a.stepSize);
    if (a.tolerance || a.preconditioner || a.substeps) setSolverOptions(a);
    if (a.rebuild) restartWith(std::move(*a.rebuild));
    for (unsigned char k : a.keys) key(k);
    if (a.springKinds) springKinds_ = *a.springKinds;
    if (a.shadows) view_.noShadows = !*a.shadows;
    if (a.antialias) antialias_ = *a.antialias;
    if (a.camera) setCameraView(*a.camera);
    if (a.hide) panelShown_ = false;
    glutPostRedisplay();
  }

  /// A scripted input: a key, or a panel action asked as the panel would.
  void scripted(const ScriptedInput& in) {
    if (in.action.empty()) return key(in.key);
    a3::app::PanelActions a;
    if (auto why = a3::app::panelAction(in.action, &opts_.spec, a))
      notify(*why);
    else
      apply(a);
  }

  /// Real time: the frame's wall time (at most kMaxFrameTime) in steps of h, for at most
  /// kStepBudget of wall time; when the budget runs out the clock slows down instead.
  void advance() {
    const Clock::time_point now = Clock::now();
    const double wall = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    debt_ += std::min(wall, kMaxFrameTime);
    const double h = sim_->stepSize();
    const long wanted = static_cast<long>(std::floor(debt_ / h));
    long done = 0;
    const Clock::time_point start = Clock::now();
    double spent = 0;
    while (done < wanted) {
      if (!sim_->step()) {
        paused_ = pausedByDivergence_ = true;
        break;
      }
      ++done;
      spent = std::chrono::duration<double>(Clock::now() - start).count();
      if (spent > kStepBudget) break;
    }
    behind_ = done < wanted && !paused_;
    debt_ = behind_ ? 0.0 : debt_ - done * h;
    frames_.frame(Clock::now(), done, spent);
    if (done > 0) picture_.record(sim_->system());
  }

  /// The scene's left edge: the panel's width while it is shown.
  int panelLeft() const { return panelShown_ ? a3::app::panelWidth(width_, height_) : 0; }

  /// The scene's view of `camera`, beside the panel.
  a3::render::View sceneView(const a3::CameraSpec& camera) const {
    const int left = panelLeft(), w = width_ - left;
    a3::render::View v = a3::render::makeView(a3::app::besidePanel(camera, width_, w), w, height_);
    v.left = left;
    return v;
  }

  void draw() {
    const Clock::time_point start = Clock::now();
    sim_->system().geometry(sim_->system().state(), geometry_);
    a3::describeOverlays(sim_->system(), overlays_, geometry_);
    // The simple system's view widens to keep its orbit and trail in the window.
    const a3::CameraSpec camera = a3::app::fitToPoints(camera_, picture_.mustSee());
    view3d_ = sceneView(camera);
    a3::render::DrawOptions d = picture_.drawOptions(view_.drawOptions(camera));
    d.wireframe = wireframe_;
    d.highlight = highlight_;
    d.checker = checker_;
    d.springKinds = springKinds_;
    d.smoothEdges = antialias_;  // the window's anti-aliasing (docs/picture.md)
    renderer_.draw(geometry_, view3d_, d);
    if (spring_) drawGrabLine();
    const Clock::time_point drawn = Clock::now();
    stages_.add(a3::app::StageTimes::kScene, std::chrono::duration<double>(drawn - start).count());

    a3::render::HudText text = hudText(camera.distance);
    if (!panelShown_) {
      text.hint = kHint;
      if (help_) text.help = kHelp;
      a3::render::drawHud(text, width_, height_);
      return;
    }
    drawPanel(text);
    stages_.add(a3::app::StageTimes::kPanel,
                std::chrono::duration<double>(Clock::now() - drawn).count());
  }

  /// The status (with the overlays' legend, whose arrows are scaled to the camera's distance),
  /// the plot and the messages, for the HUD or the panel.
  a3::render::HudText hudText(double cameraDistance) const {
    a3::app::FrameTiming timing = frames_.timing();
    timing.behind = behind_;
    a3::render::HudText text;
    text.status = a3::app::hudStatus(*sim_, opts_.solver, &timing, paused_);
    for (std::string& line : a3::app::overlayLegend(geometry_.overlays, overlays_, cameraDistance))
      text.status.push_back(std::move(line));
    if (plot_) {
      text.plot = picture_.plot();
      text.plotSeconds = picture_.plotSeconds();
    }
    text.alert = a3::app::hudAlert(*sim_, true);
    if (sim_->divergence()) {
      const std::string advice = a3::app::stabilityAdvice(opts_.solver, opts_.spec);
      if (!advice.empty()) text.alert += "; " + advice;
    } else if (!notice_.empty() && Clock::now() < noticeUntil_) {
      text.notice = notice_;  // routine, not red
    }
    return text;
  }

  /// The panel at the left, with `text`'s status, messages and plot; then what it asked.
  void drawPanel(const a3::render::HudText& text) {
    a3::app::PanelModel m;
    m.sim = sim_.get();
    m.opts = &opts_;
    m.sceneIndex = opts_.sceneFile.empty() ? long(sceneIndex_) : -1;
    m.paused = paused_;
    m.wireframe = wireframe_;
    m.checker = checker_;
    m.trail = picture_.trailShown();
    m.shadows = !view_.noShadows;
    m.antialias = antialias_;
    m.overlays = overlays_;
    m.plotOn = plot_;
    m.springKinds = springKinds_;
    m.status = text.status;
    m.alert = text.alert;
    m.notice = text.notice;
    m.earlier = earlier_;
    // An expired notice joins the earlier ones.
    if (text.notice.empty() && !notice_.empty()) m.earlier.insert(m.earlier.begin(), notice_);
    m.plot = text.plot;
    m.plotSeconds = text.plotSeconds;
    m.timings = &stages_;
    m.help = &kHelp;
    m.helpOpen = help_;
    const Clock::time_point now = Clock::now();
    const double dt = std::chrono::duration<double>(now - lastPanel_).count();
    lastPanel_ = now;
    imgui_->newFrame(width_, height_, std::min(dt, kMaxFrameTime),
                     a3::app::panelScale(width_, height_));
    a3::app::PanelActions actions;
    a3::app::drawPanel(m, generation_, edits_, actions);
    imgui_->render();
    apply(actions);
  }

  /// The mouse spring, as a line from the particle to the target.
  void drawGrabLine() {
    glDisable(GL_LIGHTING);
    glColor3f(1.0f, 1.0f, 0.2f);
    glLineWidth(2.0f);
    glBegin(GL_LINES);
    const Eigen::Vector3d a = geometry_.points.col(spring_->particle()), b = spring_->target();
    glVertex3d(a.x(), a.y(), a.z());
    glVertex3d(b.x(), b.y(), b.z());
    glEnd();
    glLineWidth(1.0f);
  }

  bool beginGrab(int x, int y) {
    a3::MechanicalSystem* mech = mechanical();
    if (!mech) return false;
    const a3::render::View v = sceneView(camera_);
    sim_->system().geometry(sim_->system().state(), geometry_);
    // Pixel centres are at +0.5; pinned particles cannot be pulled.
    const int best =
        a3::render::pickPoint(v, geometry_.points, geometry_.pinned, x + 0.5, y + 0.5, kGrabRadius);
    if (best < 0) return false;
    // The target moves in the plane through the particle that faces the camera.
    grabPoint_ = geometry_.points.col(best);
    grabNormal_ = (v.eye - camera_.target).normalized();
    const double k = kGrabOmega * kGrabOmega * mech->masses()[best];
    spring_ = &mech->addEffect(std::make_unique<a3::MouseSpring>(best, grabPoint_, k));
    sim_->restartEnergyCheck();  // the user's hand: work no scene source did
    return true;
  }

  void moveGrab(int x, int y) {
    if (!spring_) return;
    const a3::render::View v = sceneView(camera_);
    if (auto target = a3::render::pointOnPlane(v, x + 0.5, y + 0.5, grabPoint_, grabNormal_)) {
      spring_->setTarget(*target);
      sim_->restartEnergyCheck();
    }
  }

  void endDrag() {
    if (!spring_) return;
    if (a3::MechanicalSystem* mech = mechanical()) mech->removeEffect(spring_);
    spring_ = nullptr;
  }

  std::string nextScreenshotName() {
    for (;; ++screenshotCount_) {
      char name[64];
      std::snprintf(name, sizeof name, "a3-screenshot-%03d.png", screenshotCount_);
      if (!std::filesystem::exists(name)) return name;
    }
  }

  bool saveScreenshot(const std::string& path) {
    try {
      a3::render::savePng(path, a3::render::readFramebuffer(width_, height_), "screenshot");
    } catch (const a3::io::OutputError& e) {
      std::fprintf(stderr, "a3: error: %s\n", e.what());
      return false;
    }
    std::error_code ec;
    const auto full = std::filesystem::absolute(path, ec);
    std::printf("a3: saved screenshot %s\n", ec ? path.c_str() : full.string().c_str());
    std::fflush(stdout);
    return true;
  }

  a3::app::Options opts_;
  a3::app::ViewOptions view_;
  WindowOptions script_;
  std::vector<ScriptedInput> keys_;
  std::size_t nextKey_ = 0;
  long frame_ = 0;
  int exitStatus_ = 0;
  bool displayed_ = false, finished_ = false;
  std::optional<std::string> divergence_;  // the first divergence of the run

  std::unique_ptr<a3::Simulation> sim_;
  std::size_t sceneIndex_ = 0;
  char chosenSolver_ = 'r';  ///< the solver the user chose (command line, keys 1-7)
  double chosenStep_ = 0;    ///< the step the user chose, or 0 for each solver's default
  std::string notice_;
  std::vector<std::string> earlier_;  ///< the notices before notice_, newest first
  Clock::time_point noticeUntil_;
  a3::CameraSpec camera_;
  a3::render::View view3d_;
  a3::render::Renderer renderer_;
  a3::Geometry geometry_;
  int width_ = 800, height_ = 600;
  int highlight_ = -1;
  bool wireframe_ = false, help_ = false, paused_ = false, pausedByDivergence_ = false;
  bool quit_ = false, screenshotRequested_ = false;
  int screenshotCount_ = 0;

  Clock::time_point last_;
  double debt_ = 0;
  bool behind_ = false;
  a3::app::FrameClock frames_;
  a3::app::PictureState picture_{false};
  bool checker_ = false, plot_ = true;
  unsigned springKinds_ = a3::render::kAllSprings;
  unsigned overlays_ = 0;  ///< the debug overlays shown (a3::Overlay bits)

  Drag drag_ = Drag::kNone;
  int lastX_ = 0, lastY_ = 0;
  a3::MouseSpring* spring_ = nullptr;

  std::unique_ptr<a3::render::ImguiLayer> imgui_;
  bool panelShown_ = true, antialias_ = true;
  a3::app::PanelEdits edits_;
  long generation_ = 0;  ///< counts the simulations started (the panel's copy follows them)
  a3::app::StageTimes stages_;
  a3::CameraSpec sceneCamera_;  ///< where the scene's camera started (the panel's presets)
  Clock::time_point lastPanel_ = Clock::now();
  Eigen::Vector3d grabPoint_ = Eigen::Vector3d::Zero(), grabNormal_ = Eigen::Vector3d::UnitZ();
};

Window* window = nullptr;  // GLUT's callbacks are plain functions

const char kProg[] = "a3";

/// Parses the command line into opts, view and script; returns an exit status when the program
/// ends there (--help, a bad argument).
std::optional<int> parseCommandLine(int argc, char** argv, a3::app::Options& opts,
                                    a3::app::ViewOptions& view, WindowOptions& script) {
  CLI::App cli("a3: particle systems and cloth in a window", kProg);
  std::string solverArg, stepArg;
  a3::app::addCommonOptions(cli, opts, solverArg, stepArg);
  a3::app::addRunOptions(cli, opts, false);  // real time: --steps, --until, --csv, --every refused
  a3::app::addViewOptions(cli, view);
  cli.add_option("--keys", script.keys,
                 "keys to press, one per frame, separated by spaces (e.g. \"t t s w\"; "
                 "space, esc and dot by name)");
  cli.add_option("--quit-after", script.quitAfterArg, "quit after this many frames (>= 1)");
  cli.add_option("--screenshot", script.screenshot, "save the last frame as a PNG when quitting");
  cli.footer(keysFooter());
  if (auto status = a3::app::parse(cli, argc, argv, opts, solverArg, stepArg)) return status;
  script.quitAfterGiven = cli.count("--quit-after") > 0;
  return std::nullopt;
}

/// The inputs of --keys, in order; throws BadArgument on a token that is neither a key nor a
/// panel action.
std::vector<ScriptedInput> parseKeys(const std::string& text) {
  std::vector<ScriptedInput> keys;
  std::istringstream in(text);
  std::string token;
  while (in >> token) {
    ScriptedInput input;
    if (token.find('=') != std::string::npos) {
      a3::app::PanelActions ignored;
      if (auto why = a3::app::panelAction(token, nullptr, ignored))
        throw a3::app::BadArgument("--keys: " + *why);
      input.action = token;
    } else if (!parseKeyToken(token, input.key)) {
      throw a3::app::BadArgument("--keys: '" + a3::printable(token, 40) +
                                 "' is not a key; expected single characters or space, esc, "
                                 "dot, tab, or a panel action (scene=NAME, solver=L, grid=N)");
    }
    keys.push_back(input);
  }
  return keys;
}

/// Checks, before the window opens, what it would find only later: --quit-after (read into
/// script.quitAfter), the scene and the view options, the screenshot's file.
void checkBeforeOpening(const a3::app::Options& opts, a3::app::ViewOptions& view,
                        WindowOptions& script) {
  if (script.quitAfterGiven)
    script.quitAfter = a3::app::parseWhole("--quit-after", script.quitAfterArg, 1, LONG_MAX,
                                           "a whole number of frames");
  a3::CameraSpec camera;
  const a3::Simulation probe = a3::app::makeSimulation(opts, &camera);
  if (auto bad = a3::app::checkViewOptions(view, probe.system().particleCount()))
    throw a3::app::BadArgument(*bad);
  // The screenshot's folder is checked now, not when quitting; it may not be the scene.
  if (!script.screenshot.empty()) {
    if (!opts.sceneFile.empty() && a3::io::sameFile(script.screenshot, opts.sceneFile))
      throw a3::app::BadArgument("--screenshot '" + a3::printable(script.screenshot, 1024) +
                                 "' is the scene file (--scene); expected another file: an "
                                 "output never overwrites an input");
    a3::app::requirePngName("--screenshot", script.screenshot);
    a3::io::OutputFile check(script.screenshot, "screenshot");
  }
}

/// Whether there is a display ($DISPLAY) to open the window on.
bool hasDisplay() {
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

/// Starts GLUT and opens the window, width × height.
void openWindow(int width, int height) {
  // GLUT sees only the program's name: the command line's options are ours.
  int glutArgc = 1;
  char name[] = "a3";
  char* glutArgv[] = {name, nullptr};
  glutInit(&glutArgc, glutArgv);
  glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
  // A stencil for the shadows; no multisampling: the renderer smooths the edges itself
  // (DrawOptions::smoothEdges), at a fraction of its cost (docs/picture.md).
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL);
  glutInitWindowSize(width, height);
  glutCreateWindow("a3: particle systems and cloth");
}

/// Sends GLUT's callbacks (display, input, a frame timer) to `window`.
void setCallbacks() {
  glutDisplayFunc([] { window->display(); });
  glutIdleFunc([] { glutPostRedisplay(); });
  glutReshapeFunc([](int w, int h) { window->reshape(w, h); });
  glutKeyboardFunc([](unsigned char k, int x, int y) { window->typed(k, x, y, true); });
  glutKeyboardUpFunc([](unsigned char k, int x, int y) { window->typed(k, x, y, false); });
  glutSpecialFunc([](int k, int x, int y) { window->typedSpecial(k, x, y, true); });
  glutSpecialUpFunc([](int k, int x, int y) { window->typedSpecial(k, x, y, false); });
  glutMouseFunc([](int b, int s, int x, int y) { window->mouse(b, s, x, y); });
  glutMotionFunc([](int x, int y) { window->motion(x, y); });
  glutPassiveMotionFunc([](int x, int y) { window->passiveMotion(x, y); });
  // freeglut does not call display for a window it takes for invisible (under Xvfb, one with
  // a side of 1 pixel): then this timer runs the frame itself, so that a scripted run still
  // steps, draws and quits.
  static void (*frameTimer)(int) = [](int) {
    if (!window->displayedSinceLastAsked()) window->display();
    glutTimerFunc(kFrameTimerMs, frameTimer, 0);
  };
  glutTimerFunc(kFrameTimerMs, frameTimer, 0);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace a3;
  io::removeTemporariesOnSignals(kProg);
  app::Options opts;
  app::ViewOptions view;
  WindowOptions script;
  if (auto status = parseCommandLine(argc, argv, opts, view, script)) return *status;
  std::vector<ScriptedInput> keys;
  try {
    keys = parseKeys(script.keys);
    checkBeforeOpening(opts, view, script);
  } catch (const std::exception&) {
    std::fprintf(stderr, "a3: error: %s\n", app::errorMessage().c_str());
    return 2;
  }
  if (!hasDisplay()) {
    std::fprintf(stderr, "a3: no display; run under xvfb-run, or use a3-headless --png\n");
    return 1;
  }

  openWindow(opts.imageWidth, opts.imageHeight);
  std::unique_ptr<Window> win;
  try {
    win = std::make_unique<Window>(opts, view, script, std::move(keys));
  } catch (const std::exception&) {
    std::fprintf(stderr, "a3: error: %s\n", app::errorMessage().c_str());
    return 2;
  }
  window = win.get();
  setCallbacks();
  glutMainLoop();
  const int status = win->exitStatus();
  window = nullptr;
  return app::finishOutput(kProg, status);
}
