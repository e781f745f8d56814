// The energy check (system/energy_check.h): a run fed by a force that declares no source is
// stopped when theory says its energy passes the bound; the pins' work is counted, so a
// resonance driven by the swing, far beyond the bound, runs on.

#include "system/energy_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "a3/mechanical_system.h"
#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "oscillator.h"

namespace a3 {
namespace {

/// F = c m v, with c = c1 before t1 and c2 from then: negative damping (c > 0), a source that
/// says nothing of its power, or damping (c < 0).
class Feed final : public Effect {
 public:
  Feed(double m, double c1, double t1 = INFINITY, double c2 = 0.0)
      : m_(m), c1_(c1), t1_(t1), c2_(c2) {}
  std::string_view name() const override { return "feed"; }
  void addForces(ConstPoints, ConstPoints v, double t, Points f) const override {
    f += (t < t1_ ? c1_ : c2_) * m_ * v;
  }

 private:
  double m_, c1_, t1_, c2_;
};

std::unique_ptr<MechanicalSystem> fed(std::unique_ptr<Feed> feed) {
  auto s = std::make_unique<MechanicalSystem>("fed");
  s->addParticle(Eigen::Vector3d::Zero(), 1.0, Eigen::Vector3d(1, 0, 0));
  s->addEffect(std::move(feed));
  s->finalize();
  return s;
}

TEST(EnergyCheck, StopsAFeedWhenTheoryPutsItBeyondTheBound) {
  // One free particle of 1 kg at v0 = 1 m/s, no gravity: E = ½ e^{2ct}, S = max(E(0), M · 1)
  // = 1 J, so E - E(0) > kSlack S from t* = ln(2 kSlack + 1) / (2c), and the check stops the
  // run kPersist later, on its grid of checks every kInterval (rounded up to whole steps).
  const double c = 1.0, h = 1e-3;
  Simulation sim(fed(std::make_unique<Feed>(1.0, c)), findStepper('r')->make(), h);
  const long taken = sim.advance(10000);
  ASSERT_TRUE(sim.divergence());
  const double tStar = std::log(2 * EnergyCheck::kSlack + 1) / (2 * c);
  const double grid = std::ceil(EnergyCheck::kInterval / h) * h;
  const double t = (taken + 1) * h;
  EXPECT_GE(t, tStar + EnergyCheck::kPersist - 1e-9);
  EXPECT_LE(t, tStar + EnergyCheck::kPersist + 2 * grid);
  EXPECT_NE(sim.divergence()->find("the energy has been beyond"), std::string::npos)
      << *sim.divergence();
  EXPECT_TRUE(sim.system().state().allFinite());
}

TEST(EnergyCheck, AnExcessThatPassesIsNotADivergence) {
  // A kick, as a projection's correction gives one: the feed c = 20 for 0.12 s puts E at
  // ½ e^{2 · 20 · 0.12} ≈ 61 J, 60 S beyond E(0); then damping c = -50 takes E below the
  // bound again within ln(61 / 10.5) / 100 ≈ 0.018 s, less than kPersist.
  Simulation sim(fed(std::make_unique<Feed>(1.0, 20.0, 0.12, -50.0)), findStepper('r')->make(),
                 1e-3);
  EXPECT_EQ(sim.advance(2000), 2000) << sim.divergence().value_or("");
  EXPECT_GT(sim.largestEnergyExcess(), 5 * EnergyCheck::kSlack);
}

TEST(EnergyCheck, CountsThePinsWorkSoASwingDrivenResonanceRunsOn) {
  // A bob on a spring of rest length 0 to a pin, the pin swung at the spring's own frequency:
  // the amplitude grows by ω A t / 4 and E by far more than kSlack S, all of it the pin's work.
  const double T = 2.0, w = 2 * std::acos(-1.0) / T, A = 0.6;
  auto owned = testing::makeOscillator(w * w, 1.0);
  MechanicalSystem& s = *owned;
  s.swing() = Swing(Eigen::Vector3d::UnitX(), A, T);
  s.swing().start(0.0);
  const double e0 = s.energy(s.state(), 0.0);
  Simulation sim(std::move(owned), findStepper('r')->make(), 1e-3);
  ASSERT_EQ(sim.advance(20000), 20000) << *sim.divergence();
  const double e = s.energy(s.state(), s.time());
  const double scale = e0;  // S = max(|E(0)|, M · 1 m²/s²) = ½ k x0² ≈ 4.9 J
  EXPECT_GT(e - e0, 5 * EnergyCheck::kSlack * scale) << "the drive did not pump the bob";
  EXPECT_LT(sim.largestEnergyExcess(), 1.0);
}

}  // namespace
}  // namespace a3
