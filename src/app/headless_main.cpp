// a3-headless: the simulation without a window (trajectories as CSV, frames as PNG).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "a3/stepper_registry.h"
#include "antialiased_frame.h"
#include "arguments.h"
#include "csv_writer.h"
#include "folder_lock.h"
#include "hud.h"
#include "hud_status.h"
#include "image.h"
#include "imgui_layer.h"
#include "obj_writer.h"
#include "offscreen_context.h"
#include "options.h"
#include "output_file.h"
#include "overlay_legend.h"
#include "panel.h"
#include "picture_state.h"
#include "renderer.h"
#include "scene/printable.h"
#include "scene/scene_json.h"
#include "simple_lesson.h"
#include "steppers/implicit_euler.h"
#include "surface_uv.h"
#include "system/overlays.h"
#include "view_options.h"

namespace {

/// The options only a3-headless has: where the pictures go.
struct FrameOptions {
  std::string png;         ///< the final frame
  std::string frames;      ///< a directory for a numbered series
  std::string obj;         ///< a directory for a numbered series of OBJ meshes
  double fps = 30.0;       ///< frames per simulated second in the series
  bool overwrite = false;  ///< --frames may replace the frames a folder already holds
  bool hud = false;        ///< draw the status text into the pictures
  std::string fpsArg;      ///< --fps as given, read by checkFrameOptions
  bool fpsGiven = false;   ///< --fps was on the command line

  /// Whether a numbered series (--frames, --obj) is written.
  bool series() const { return !frames.empty() || !obj.empty(); }
};

/// Draws the current state into the offscreen context and returns the picture: the scene, and
/// with --hud the panel beside it (or, with --no-panel, the HUD's text over it).
class FrameRenderer {
 public:
  FrameRenderer(const a3::app::Options& opts, const a3::CameraSpec& camera,
                const a3::app::ViewOptions& view, bool hud, const a3::ParticleSystem& system)
      : opts_(opts),
        context_(opts.imageWidth, opts.imageHeight),
        camera_(camera),
        view_(view),
        draw_(view.drawOptions(camera)),
        hud_(hud),
        antialias_(!view.noAntialias),
        overlays_(view.overlays),
        picture_(view.trail) {
    picture_.reset(system);
    if (hud_ && !view.noPanel) panel_ = std::make_unique<a3::render::ImguiLayer>();
  }

  /// After each step: the trail and the plot follow the run, not only the frames.
  void record(const a3::ParticleSystem& system) { picture_.record(system); }

  a3::render::Image render(const a3::Simulation& sim, char solver) {
    sim.system().geometry(sim.system().state(), geometry_);
    a3::describeOverlays(sim.system(), overlays_, geometry_);
    // The simple system's view widens to keep its whole orbit and trail in the picture.
    const a3::CameraSpec camera = a3::app::fitToPoints(camera_, picture_.mustSee());
    const int left = panel_ ? a3::app::panelWidth(context_.width(), context_.height()) : 0;
    const int sceneWidth = context_.width() - left;
    a3::render::View view = a3::render::makeView(
        a3::app::besidePanel(camera, context_.width(), sceneWidth), sceneWidth, context_.height());
    view.left = left;
    a3::render::DrawOptions options = picture_.drawOptions(draw_);
    options.referenceFloor = a3::render::referenceFloorFor(camera);
    a3::render::Image img =
        a3::app::drawFrame(context_, renderer_, geometry_, view, options, antialias_);
    if (!hud_) return img;
    if (panel_) {
      drawPanel(sim, solver);
      return context_.image();
    }
    a3::render::HudText text;
    text.status = a3::app::hudStatus(sim, solver, nullptr, false);
    for (std::string& line : a3::app::overlayLegend(geometry_.overlays, overlays_, camera.distance))
      text.status.push_back(std::move(line));
    text.alert = a3::app::hudAlert(sim, false);  // no key to press in a picture
    text.plot = picture_.plot();
    text.plotSeconds = picture_.plotSeconds();
    a3::render::drawHud(text, view.width, view.height);
    return context_.image();
  }

  const a3::Geometry& geometry() const { return geometry_; }
  const a3::app::PictureState& picture() const { return picture_; }

 private:
  /// The window's panel as it would show this state: laid out once, then drawn.
  void drawPanel(const a3::Simulation& sim, char solver) {
    a3::app::PanelModel m;
    m.sim = &sim;
    m.opts = &opts_;
    const auto& all = a3::scenes();
    for (std::size_t k = 0; k < all.size() && opts_.sceneFile.empty(); ++k)
      if (all[k].name == opts_.system) m.sceneIndex = long(k);
    m.wireframe = view_.wireframe;
    m.checker = view_.checker;
    m.trail = picture_.trailShown();
    m.shadows = !view_.noShadows;
    m.antialias = antialias_;
    m.springKinds = view_.springKinds;
    m.status = a3::app::hudStatus(sim, solver, nullptr, false);
    m.alert = a3::app::hudAlert(sim, false);
    m.plot = picture_.plot();
    m.plotSeconds = picture_.plotSeconds();
    m.interactive = false;
    const int w = context_.width(), h = context_.height();
    for (int pass = 0; pass < 2; ++pass) {
      panel_->newFrame(w, h, 1.0 / 30.0, a3::app::panelScale(w, h));
      a3::app::PanelActions ignored;
      a3::app::drawPanel(m, 0, edits_, ignored);
      if (pass == 0)
        panel_->discard();
      else
        panel_->render();
    }
  }

  const a3::app::Options& opts_;
  a3::app::OffscreenContext context_;
  a3::CameraSpec camera_;
  a3::app::ViewOptions view_;
  a3::render::DrawOptions draw_;
  bool hud_, antialias_;
  unsigned overlays_;
  a3::render::Renderer renderer_;
  a3::app::PictureState picture_;
  a3::Geometry geometry_;
  std::unique_ptr<a3::render::ImguiLayer> panel_;  ///< after the context, which it draws into
  a3::app::PanelEdits edits_;
};

/// The name the summary and messages give the scene: its own (escaped, one line), or its
/// system's type when it has none.
std::string sceneLabel(const a3::SceneSpec& spec) {
  return spec.name.empty() ? std::string(spec.system.typeName()) : a3::printable(spec.name, 60);
}

std::string quoted(const std::string& path) { return "'" + a3::printable(path, 1024) + "'"; }

/// A series' files: frame_NNNNN.png (--frames) or mesh_NNNNN.obj (--obj).
struct SeriesKind {
  const char* option;  ///< "--frames"
  const char* prefix;  ///< "frame_"
  const char* ext;     ///< ".png"
  const char* what;    ///< "frame"
};
constexpr SeriesKind kPngSeries{"--frames", "frame_", ".png", "frame"};
constexpr SeriesKind kObjSeries{"--obj", "mesh_", ".obj", "mesh"};

bool isSeriesFile(const std::filesystem::path& p, const SeriesKind& kind) {
  const std::string name = p.filename().string();
  return name.rfind(kind.prefix, 0) == 0 && p.extension() == kind.ext;
}

std::string seriesName(const SeriesKind& kind, long k) {
  char name[48];
  std::snprintf(name, sizeof name, "%s%05ld%s", kind.prefix, k, kind.ext);
  return name;
}

/// Refuses an output that would overwrite the scene file or another output.
void checkDistinct(const a3::app::Options& opts, const FrameOptions& frames) {
  struct Named {
    const char* option;
    const std::string& path;
  };
  const Named outputs[] = {{"--csv", opts.csv}, {"--png", frames.png}};
  for (const Named& out : outputs) {
    if (out.path.empty()) continue;
    if (!opts.sceneFile.empty() && a3::io::sameFile(out.path, opts.sceneFile))
      throw a3::app::BadArgument(std::string(out.option) + " " + quoted(out.path) +
                                 " is the scene file (--scene); expected another file: an "
                                 "output never overwrites an input");
  }
  if (!opts.csv.empty() && !frames.png.empty() && a3::io::sameFile(opts.csv, frames.png))
    throw a3::app::BadArgument("--csv and --png name the same file " + quoted(opts.csv) +
                               "; expected two different files");
  // A file a series may write: the scene (an input), the CSV or the final PNG.
  const Named files[] = {{"--scene", opts.sceneFile}, {"--csv", opts.csv}, {"--png", frames.png}};
  const std::pair<const SeriesKind*, const std::string*> series[] = {{&kPngSeries, &frames.frames},
                                                                     {&kObjSeries, &frames.obj}};
  for (const auto& [kind, folder] : series) {
    if (folder->empty()) continue;
    for (const Named& file : files) {
      if (file.path.empty()) continue;
      if (a3::io::sameFile(file.path, *folder))
        throw a3::app::BadArgument(std::string(file.option) + " " + quoted(file.path) + " is the " +
                                   kind->option + " folder; expected a file outside it");
      const std::filesystem::path p(a3::io::finalPath(file.path));  // where it is written
      if (isSeriesFile(p, *kind) &&
          a3::io::sameFile(p.has_parent_path() ? p.parent_path().string() : ".", *folder))
        throw a3::app::BadArgument(std::string(file.option) + " " + quoted(file.path) +
                                   " is a file the " + kind->option + " series in " +
                                   quoted(*folder) + " writes; expected a name outside " +
                                   kind->prefix + "*" + kind->ext + " there");
    }
  }
}

/// Makes a series' folder ready before the run: created if missing, locked for the run (in
/// `locks`), writable, and without older files of the series (which would mix with the new one)
/// unless --overwrite, which removes them. Returns the number of older files removed.
long prepareSeries(const std::string& folder, const SeriesKind& kind, bool overwrite,
                   std::vector<a3::io::FolderLock>& locks) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder))
    throw a3::io::OutputError(std::string("cannot create the ") + kind.option + " directory " +
                              quoted(folder) + ": " + (ec ? ec.message() : "not a directory"));
  // The folder is this run's until it ends (both series may share it), before it is read.
  if (std::none_of(locks.begin(), locks.end(), [&](const a3::io::FolderLock& l) {
        return a3::io::sameFile(l.folder(), folder);
      }))
    locks.emplace_back(folder, kind.option);
  std::vector<fs::path> old;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (isSeriesFile(it->path(), kind)) old.push_back(it->path());
  if (ec)
    throw a3::io::OutputError(std::string("cannot read the ") + kind.option + " directory " +
                              quoted(folder) + ": " + ec.message());
  { a3::io::OutputFile probe((fs::path(folder) / seriesName(kind, 0)).string(), kind.what); }
  if (!old.empty() && !overwrite)
    throw a3::app::BadArgument(std::string(kind.option) + " " + quoted(folder) + " already holds " +
                               std::to_string(old.size()) + " " + kind.what + "s (" + kind.prefix +
                               "*" + kind.ext +
                               "); expected a new or empty folder, or --overwrite to replace "
                               "them");
  for (const fs::path& p : old)
    if (!fs::remove(p, ec) || ec)
      throw a3::io::OutputError(std::string("cannot remove the old ") + kind.what + " " +
                                quoted(p.string()) + ": " + ec.message());
  return static_cast<long>(old.size());
}

const char kProg[] = "a3-headless";

/// Adds the options only a3-headless has to cli: the pictures, the meshes and their rate.
void addFrameOptions(CLI::App& cli, FrameOptions& frames) {
  cli.add_option("--png", frames.png, "render the final frame to this PNG file (size: --size WxH)");
  cli.add_option("--frames", frames.frames,
                 "write a numbered PNG series frame_00000.png ... into this "
                 "directory, at --fps frames per simulated second");
  cli.add_option("--obj", frames.obj,
                 "write a numbered series of Wavefront OBJ meshes mesh_00000.obj ... (positions, "
                 "normals, (u, v), faces) into this directory, at the frames' times");
  cli.add_option("--fps", frames.fpsArg,
                 "frames per simulated second of the --frames and --obj series (0 < F <= 1000, "
                 "default 30)");
  cli.add_flag("--overwrite", frames.overwrite,
               "let --frames and --obj replace the files a folder already holds of their "
               "series (they are removed first)");
  cli.add_flag("--hud", frames.hud,
               "draw the window's panel beside the scene (status, solver, parameters, energy "
               "plot) into the pictures; with --no-panel, the status text over the scene");
}

/// Parses the command line into opts, view and frames; returns an exit status when the program
/// ends there (--help, a bad argument).
std::optional<int> parseCommandLine(int argc, char** argv, a3::app::Options& opts,
                                    a3::app::ViewOptions& view, FrameOptions& frames) {
  CLI::App cli("a3-headless: particle systems and cloth without a window", kProg);
  std::string solverArg, stepArg;
  a3::app::addCommonOptions(cli, opts, solverArg, stepArg);
  a3::app::addRunOptions(cli, opts, true);
  a3::app::addViewOptions(cli, view);
  addFrameOptions(cli, frames);
  if (auto status = a3::app::parse(cli, argc, argv, opts, solverArg, stepArg)) return status;
  frames.fpsGiven = cli.count("--fps") > 0;
  return std::nullopt;
}

/// Checks --fps and --overwrite, which need a series, and reads --fps into frames.fps.
void checkFrameOptions(FrameOptions& frames) {
  if (!frames.series() && (frames.fpsGiven || frames.overwrite))
    throw a3::app::BadArgument(std::string(frames.fpsGiven ? "--fps" : "--overwrite") +
                               " needs --frames DIR or --obj DIR");
  if (frames.hud && frames.png.empty() && frames.frames.empty())
    throw a3::app::BadArgument(
        "--hud draws the status and the energy plot into pictures; expected --png FILE or "
        "--frames DIR as well");

  if (frames.fpsGiven) {
    const std::string expected = "a number of frames per simulated second from above 0 to 1000";
    frames.fps = a3::app::parseFinite("--fps", frames.fpsArg, expected);
    if (!(frames.fps > 0.0) || frames.fps > 1000.0)
      throw a3::app::BadArgument("--fps " + frames.fpsArg + ": expected " + expected);
  }
}

/// The most frames (and meshes) a series writes: its five-digit names, frame_00000 to
/// frame_99999 (docs/usage.md).
constexpr long kMaxSeriesFrames = 100000;

/// Refuses, before the run, a series longer than kMaxSeriesFrames: frames at t = k / fps for
/// every k with k / fps <= the run's end.
void checkSeriesLength(const a3::app::Options& opts, const FrameOptions& frames) {
  const double end = static_cast<double>(opts.steps) * opts.h;
  const double count = std::floor(end * frames.fps * (1.0 + 1e-9)) + 1.0;
  if (count <= static_cast<double>(kMaxSeriesFrames)) return;
  char text[200];
  std::snprintf(text, sizeof text,
                "%s: the run would write %.6g frames (%.6g s at %g per second); expected at most "
                "%ld (a shorter run or a lower --fps)",
                frames.frames.empty() ? "--obj" : "--frames", count, end, frames.fps,
                kMaxSeriesFrames);
  throw a3::app::BadArgument(text);
}

/// The run's outputs: the CSV trajectory, the final PNG, and the PNG and OBJ series.
class Outputs {
 public:
  /// Opens (or probes) every output, and makes the series' folders ready.
  Outputs(const a3::app::Options& opts, const FrameOptions& frames,
          const a3::app::ViewOptions& view, const a3::CameraSpec& camera,
          const a3::ParticleSystem& system)
      : opts_(opts), frames_(frames) {
    // Every output is checked before the run: an error is found at once, not after it.
    checkDistinct(opts, frames);
    if (!frames.png.empty()) a3::app::requirePngName("--png", frames.png);
    if (!opts.csv.empty()) csv_ = std::make_unique<a3::app::CsvWriter>(opts.csv);
    if (!frames.png.empty()) a3::io::OutputFile probe(frames.png, "PNG file");
    if (frames.series()) checkSeriesLength(opts, frames);
    replaced_ = frames.frames.empty()
                    ? 0
                    : prepareSeries(frames.frames, kPngSeries, frames.overwrite, locks_);
    replacedMeshes_ =
        frames.obj.empty() ? 0 : prepareSeries(frames.obj, kObjSeries, frames.overwrite, locks_);
    if (!frames.png.empty() || !frames.frames.empty())
      pictures_ = std::make_unique<FrameRenderer>(opts, camera, view, frames.hud, system);
    uv_ = a3::app::surfaceCoordinates(system);
  }

  /// Before the first step: the series' frames due at t = 0, the trajectory's first row.
  void begin(const a3::Simulation& sim) {
    if (frames_.series()) writeSeries(sim);
    if (csv_) csv_->write(0, sim.system());
  }

  /// After step k: the trajectory every --every steps and at the last, the trail, the series.
  void afterStep(long k, const a3::Simulation& sim) {
    if (csv_ && (k % opts_.every == 0 || k == opts_.steps)) csv_->write(k, sim.system());
    if (pictures_) pictures_->record(sim.system());
    if (frames_.series()) writeSeries(sim);
  }

  /// After the run: the trajectory completed, the final PNG written.
  void end(const a3::Simulation& sim) {
    if (csv_) csv_->close();
    // The last sane state, also after a divergence (it shows where things went wrong).
    if (!frames_.png.empty())
      a3::render::savePng(frames_.png, pictures_->render(sim, opts_.solver));
  }

  /// The summary's "wrote ..." lines: the final PNG and the series.
  void printWritten() const {
    if (!frames_.png.empty()) std::printf("wrote %s\n", a3::printable(frames_.png, 1024).c_str());
    if (!frames_.frames.empty()) {
      std::printf("wrote %ld frames to %s", nextFrame_,
                  a3::printable(frames_.frames, 1024).c_str());
      if (replaced_ > 0) std::printf(" (removed %ld older frames first)", replaced_);
      std::printf("\n");
    }
    if (!frames_.obj.empty()) {
      std::printf("wrote %ld meshes to %s", nextFrame_, a3::printable(frames_.obj, 1024).c_str());
      if (replacedMeshes_ > 0) std::printf(" (removed %ld older meshes first)", replacedMeshes_);
      std::printf("\n");
    }
  }

 private:
  /// Whether the series' next frame is due. The series samples the state at t_k = k / fps:
  /// frame k is the first state with t >= t_k (up to round-off), so its rate does not depend on h.
  bool frameDue(const a3::Simulation& sim) const {
    return sim.system().time() >= nextFrame_ / frames_.fps - 1e-9 * (1.0 + sim.system().time());
  }

  /// Writes every frame (PNG) and mesh (OBJ) of the series that is due.
  void writeSeries(const a3::Simulation& sim) {
    while (frameDue(sim)) {
      if (!frames_.frames.empty())
        a3::render::savePng(
            (std::filesystem::path(frames_.frames) / seriesName(kPngSeries, nextFrame_)).string(),
            pictures_->render(sim, opts_.solver), "frame");
      if (!frames_.obj.empty()) {
        sim.system().geometry(sim.system().state(), mesh_);
        a3::app::writeObj(
            (std::filesystem::path(frames_.obj) / seriesName(kObjSeries, nextFrame_)).string(),
            mesh_, uv_ ? &*uv_ : nullptr);
      }
      ++nextFrame_;
    }
  }

  const a3::app::Options& opts_;
  const FrameOptions& frames_;
  std::unique_ptr<a3::app::CsvWriter> csv_;
  std::unique_ptr<FrameRenderer> pictures_;
  std::optional<Eigen::Matrix2Xd> uv_;
  a3::Geometry mesh_;
  long replaced_ = 0, replacedMeshes_ = 0;  ///< older files --overwrite removed
  long nextFrame_ = 0;                      ///< the next frame (and mesh) of the series
  std::vector<a3::io::FolderLock> locks_;   ///< the series' folders, held for the run
};

/// Runs opts.steps steps, or until a divergence (then in `divergence`), feeding the outputs;
/// says on stderr how many inner solves did not converge. Returns the wall time of the run.
double runSteps(a3::Simulation& sim, const a3::app::Options& opts, Outputs& out,
                std::optional<std::string>& divergence) {
  out.begin(sim);
  const auto start = std::chrono::steady_clock::now();
  long warned = 0;  // steps whose inner solve did not converge
  std::string firstWarning;
  for (long k = 1; k <= opts.steps; ++k) {
    if (!sim.step()) {
      divergence = *sim.divergence();
      break;
    }
    if (sim.hasWarning() && warned++ == 0) firstWarning = *sim.warning();
    out.afterStep(k, sim);
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (warned > 0)
    std::fprintf(stderr, "a3-headless: warning: %ld step(s) did not converge; the first: %s\n",
                 warned, firstWarning.c_str());
  return wall;
}

/// The divergence on stderr, with the scene, the solver and what to try instead.
void reportDivergence(const std::string& divergence, const a3::app::Options& opts) {
  const std::string advice = a3::app::stabilityAdvice(opts.solver, opts.spec);
  std::fprintf(stderr, "a3-headless: %s (scene %s, solver %c)%s%s\n", divergence.c_str(),
               sceneLabel(opts.spec).c_str(), opts.solver, advice.empty() ? "" : "; ",
               advice.c_str());
}

/// The summary line on stdout: scene, solver, h, steps, simulated and wall time.
void printSummary(const a3::app::Options& opts, const a3::Simulation& sim, double wall) {
  // Implicit Euler's preconditioner beside it: what its CG iterations and time depend on.
  std::string preconditioner;
  if (const std::string_view name = sim.stepper().preconditionerName(); !name.empty())
    preconditioner = " preconditioner=" + std::string(name);
  std::printf("system=%s solver=%c (%s)%s h=%g steps=%ld t=%.6g wall=%.4fs\n",
              sceneLabel(opts.spec).c_str(), opts.solver, std::string(sim.stepper().name()).c_str(),
              preconditioner.c_str(), opts.h, sim.steps(), sim.system().time(), wall);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace a3;
  // An interrupted run removes its unfinished files and leaves the named ones untouched.
  io::removeTemporariesOnSignals(kProg);
  app::Options opts;
  app::ViewOptions view;
  FrameOptions frames;
  if (auto status = parseCommandLine(argc, argv, opts, view, frames)) return *status;
  if (opts.printScene) {
    a3::app::writeOut(sceneToJson(opts.spec));
    return app::finishOutput(kProg, 0);
  }

  std::optional<std::string> divergence;
  try {
    checkFrameOptions(frames);
    CameraSpec camera;
    Simulation sim = app::makeSimulation(opts, &camera);
    if (auto bad = app::checkViewOptions(view, sim.system().particleCount()))
      throw app::BadArgument(*bad);
    Outputs out(opts, frames, view, camera, sim.system());
    const double wall = runSteps(sim, opts, out, divergence);
    out.end(sim);
    if (divergence) {
      reportDivergence(*divergence, opts);
      return app::finishOutput(kProg, 3);
    }
    printSummary(opts, sim, wall);
    out.printWritten();
  } catch (const std::exception&) {
    // Bad arguments found late, unwritable outputs, scenes a builder refuses: exit 2, and a
    // divergence that happened before the error is still told.
    std::fprintf(stderr, "a3-headless: error: %s\n", app::errorMessage().c_str());
    if (divergence)
      std::fprintf(stderr, "a3-headless: %s (scene %s, solver %c)\n", divergence->c_str(),
                   sceneLabel(opts.spec).c_str(), opts.solver);
    return app::finishOutput(kProg, divergence ? 3 : 2);
  }
  return app::finishOutput(kProg, 0);
}
