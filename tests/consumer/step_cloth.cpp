// A program of a library user's, built against the installed a3::core with only its installed
// headers: it steps the built-in cloth with RK4 and checks that it hangs below its pins; adds a
// force of its own (a steady push along +z) and checks that it moves the cloth that way; loads
// a scene file and steps it with the solver the file names.
#include <a3/a3.h>
#include <a3/effect.h>

#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

namespace {

// F_i = m_i a for every particle: a uniform acceleration a along +z.
class Push final : public a3::Effect {
 public:
  Push(const Eigen::VectorXd& masses, double a) : masses_(masses), a_(a) {}
  std::string_view name() const override { return "push"; }
  void addForces(a3::ConstPoints, a3::ConstPoints, double, a3::Points f) const override {
    for (Eigen::Index i = 0; i < f.cols(); ++i) f(2, i) += masses_[i] * a_;
  }

 private:
  Eigen::VectorXd masses_;
  double a_;
};

double meanZ(const a3::Simulation& sim) {
  return a3::positions(sim.system().state()).row(2).mean();
}
double lowestY(const a3::Simulation& sim) {
  return a3::positions(sim.system().state()).row(1).minCoeff();
}

bool check(bool ok, const char* what) {
  std::printf("%s: %s\n", ok ? "ok" : "FAILED", what);
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) return std::printf("usage: step_cloth SCENE.json\n"), 2;
  bool ok = true;

  // The built-in cloth under RK4 for 3 s: pins at y = 1, the cloth 2 long.
  a3::Simulation cloth = a3::builtInScene("cloth");
  cloth.setStepper(a3::findStepper('r')->make());
  cloth.setStepSize(0.01);
  if (cloth.advance(300) != 300)
    return std::printf("diverged: %s\n", cloth.divergence()->c_str()), 1;
  ok &= check(lowestY(cloth) < -0.5 && lowestY(cloth) > -1.5, "the cloth hangs below its pins");

  // The same cloth with a push of 2 m/s² along +z: after 1 s it lies further along +z than the
  // cloth without it.
  a3::Simulation plain = a3::builtInScene("cloth");
  a3::Simulation pushed = a3::builtInScene("cloth");
  a3::MechanicalSystem& system = *pushed.system().mechanical();
  system.addEffect(std::make_unique<Push>(system.masses(), 2.0));
  const long second = static_cast<long>(1.0 / pushed.stepSize());
  plain.advance(second);
  pushed.advance(second);
  std::printf("mean z after 1 s: %.3f without the push, %.3f with it\n", meanZ(plain),
              meanZ(pushed));
  ok &= check(meanZ(pushed) > meanZ(plain) + 0.05, "an effect of its own moves the cloth");

  // A scene file, stepped by the solver it names for 1 s.
  a3::Simulation scene = a3::loadScene(argv[1]);
  const long steps = static_cast<long>(1.0 / scene.stepSize());
  ok &= check(scene.advance(steps) == steps, "the scene file runs without diverging");
  std::printf("%s: %ld steps of %s, lowest point y = %.3f\n", argv[1], steps,
              std::string(scene.stepper().name()).c_str(), lowestY(scene));
  return ok ? 0 : 1;
}
