// a3-headless: the simulation without a window (trajectories as CSV, frames as PNG).

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "a3/scene_json.h"
#include "a3/stepper_registry.h"
#include "csv_writer.h"
#include "hud.h"
#include "hud_status.h"
#include "image.h"
#include "offscreen_context.h"
#include "options.h"
#include "renderer.h"
#include "view_options.h"

namespace {

constexpr double kDefaultUntil = 5.0;  // simulated seconds when neither --steps nor --until

/// The options only a3-headless has: where the pictures go.
struct FrameOptions {
  std::string png;     ///< the final frame
  std::string frames;  ///< a directory for a numbered series
  double fps = 30.0;   ///< frames per simulated second in the series
  bool hud = false;    ///< draw the status text into the pictures
};

/// Draws the current state into the offscreen context and returns the picture.
class FrameRenderer {
 public:
  FrameRenderer(int width, int height, const a3::CameraSpec& camera,
                const a3::app::ViewOptions& view, bool hud)
      : context_(width, height),
        view_(a3::render::makeView(camera, width, height)),
        draw_(view.drawOptions(camera)),
        hud_(hud) {}

  a3::render::Image render(const a3::Simulation& sim, char solver) {
    sim.system().geometry(sim.system().state(), geometry_);
    renderer_.draw(geometry_, view_, draw_);
    if (hud_) {
      a3::render::HudText text;
      text.status = a3::app::hudStatus(sim, solver, nullptr, false);
      text.alert = a3::app::hudAlert(sim);
      a3::render::drawHud(text, view_.width, view_.height);
    }
    return context_.image();
  }

 private:
  a3::app::OffscreenContext context_;
  a3::render::View view_;
  a3::render::DrawOptions draw_;
  bool hud_;
  a3::render::Renderer renderer_;
  a3::Geometry geometry_;
};

void writeOrThrow(const std::string& path, const a3::render::Image& img) {
  if (!a3::render::writePng(path, img))
    throw std::runtime_error("cannot write the PNG file '" + path + "'");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace a3;
  CLI::App cli("a3-headless: particle systems and cloth without a window", "a3-headless");
  app::Options opts;
  std::string solverArg, stepArg;
  app::addCommonOptions(cli, opts, solverArg, stepArg);
  app::ViewOptions view;
  app::addViewOptions(cli, view);
  FrameOptions frames;
  cli.add_option("--png", frames.png, "render the final frame to this PNG file (size: --size WxH)");
  auto* dir = cli.add_option("--frames", frames.frames,
                             "write a numbered PNG series frame_00000.png ... into this "
                             "directory, at --fps frames per simulated second");
  cli.add_option("--fps", frames.fps, "frames per simulated second of the --frames series")
      ->capture_default_str()
      ->needs(dir);
  cli.add_flag("--hud", frames.hud, "draw the status text (system, solver, h, t, energy) into "
                                    "the pictures");
  if (auto status = app::parse(cli, argc, argv, opts, solverArg, stepArg)) return *status;
  if (opts.printScene) {
    std::fputs(sceneToJson(opts.spec).c_str(), stdout);
    return 0;
  }
  if (!(frames.fps > 0.0 && std::isfinite(frames.fps)) || frames.fps > 1000.0) {
    std::fprintf(stderr, "a3-headless: error: --fps %g: expected a number of frames per "
                         "simulated second from above 0 to 1000\n", frames.fps);
    return 2;
  }

  try {
    CameraSpec camera;
    Simulation sim = app::makeSimulation(opts, &camera);
    if (auto bad = app::checkViewOptions(view, sim.system().particleCount())) {
      std::fprintf(stderr, "a3-headless: error: %s\n", bad->c_str());
      return 2;
    }
    std::unique_ptr<app::CsvWriter> csv;
    if (!opts.csv.empty()) csv = std::make_unique<app::CsvWriter>(opts.csv);

    std::unique_ptr<FrameRenderer> pictures;
    if (!frames.png.empty() || !frames.frames.empty())
      pictures = std::make_unique<FrameRenderer>(opts.imageWidth, opts.imageHeight, camera,
                                                 view, frames.hud);
    // The series samples the state at t_k = k / fps: frame k is the first state with t >= t_k
    // (up to round-off), so its rate does not depend on h.
    long nextFrame = 0;
    auto frameDue = [&] {
      return sim.system().time() >= nextFrame / frames.fps - 1e-9 * (1.0 + sim.system().time());
    };
    auto writeFrames = [&] {
      while (frameDue()) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%05ld.png", nextFrame);
        writeOrThrow((std::filesystem::path(frames.frames) / name).string(),
                     pictures->render(sim, opts.solver));
        ++nextFrame;
      }
    };
    if (!frames.frames.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(frames.frames, ec);
      if (ec) throw std::runtime_error("cannot create the frames directory '" + frames.frames +
                                       "': " + ec.message());
      writeFrames();
    }

    const long total = opts.stepCount(kDefaultUntil);
    if (csv) csv->write(0, sim.system());
    const auto start = std::chrono::steady_clock::now();
    bool ok = true;
    long warned = 0;            // steps whose inner solve did not converge
    std::string firstWarning;
    for (long k = 1; k <= total; ++k) {
      if (!sim.step()) {
        ok = false;
        break;
      }
      if (sim.warning() && warned++ == 0) firstWarning = *sim.warning();
      if (csv && (k % opts.every == 0 || k == total)) csv->write(k, sim.system());
      if (!frames.frames.empty()) writeFrames();
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (csv) csv->close();
    // The last sane state, also after a divergence (it shows where things went wrong).
    if (!frames.png.empty()) writeOrThrow(frames.png, pictures->render(sim, opts.solver));

    if (warned > 0)
      std::fprintf(stderr, "a3-headless: warning: %ld step(s) did not converge; the first: %s\n",
                   warned, firstWarning.c_str());
    if (!ok) {
      const std::string advice = app::stabilityAdvice(opts.solver, opts.spec);
      std::fprintf(stderr, "a3-headless: %s (scene %s, solver %c)%s%s\n",
                   sim.divergence()->c_str(), opts.spec.name.c_str(), opts.solver,
                   advice.empty() ? "" : "; ", advice.c_str());
      return 3;
    }
    std::printf("system=%s solver=%c (%s) h=%g steps=%ld t=%.6g wall=%.4fs\n",
                opts.spec.name.c_str(), opts.solver, std::string(sim.stepper().name()).c_str(),
                opts.h, sim.steps(), sim.system().time(), wall);
    if (!frames.png.empty()) std::printf("wrote %s\n", frames.png.c_str());
    if (!frames.frames.empty())
      std::printf("wrote %ld frames to %s\n", nextFrame, frames.frames.c_str());
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "a3-headless: error: %s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "a3-headless: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
