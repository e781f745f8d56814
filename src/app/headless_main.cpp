// a3-headless: the simulation without a window (trajectories as CSV).

#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "a3/scene_json.h"
#include "a3/stepper_registry.h"
#include "csv_writer.h"
#include "options.h"

namespace {
constexpr double kDefaultUntil = 5.0;  // simulated seconds when neither --steps nor --until
}

int main(int argc, char** argv) {
  using namespace a3;
  CLI::App cli("a3-headless: particle systems and cloth without a window", "a3-headless");
  app::Options opts;
  std::string solverArg, stepArg;
  app::addCommonOptions(cli, opts, solverArg, stepArg);
  if (auto status = app::parse(cli, argc, argv, opts, solverArg, stepArg)) return *status;
  if (opts.printScene) {
    std::fputs(sceneToJson(opts.spec).c_str(), stdout);
    return 0;
  }

  try {
    Simulation sim = app::makeSimulation(opts);
    std::unique_ptr<app::CsvWriter> csv;
    if (!opts.csv.empty()) csv = std::make_unique<app::CsvWriter>(opts.csv);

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
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (csv) csv->close();

    if (warned > 0)
      std::fprintf(stderr, "a3-headless: warning: %ld step(s) did not converge; the first: %s\n",
                   warned, firstWarning.c_str());
    if (!ok) {
      std::fprintf(stderr, "a3-headless: %s (scene %s, solver %c)\n",
                   sim.divergence()->c_str(), opts.spec.name.c_str(), opts.solver);
      return 3;
    }
    std::printf("system=%s solver=%c (%s) h=%g steps=%ld t=%.6g wall=%.4fs\n",
                opts.spec.name.c_str(), opts.solver, std::string(sim.stepper().name()).c_str(),
                opts.h, sim.steps(), sim.system().time(), wall);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "a3-headless: error: %s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "a3-headless: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
