// Steps the default cloth for 3 s with RK4 through the installed a3::core, and checks that it
// fell and hangs below its pins.
#include <a3/cloth_system.h>
#include <a3/simulation.h>
#include <a3/stepper_registry.h>

#include <cstdio>
#include <memory>

int main() {
  auto cloth = std::make_unique<a3::ClothSystem>();
  const a3::ClothSystem& view = *cloth;
  a3::Simulation sim(std::move(cloth), a3::findStepper('r')->make(), 0.01);
  if (sim.advance(300) != 300) return std::printf("diverged: %s\n", sim.divergence()->c_str()), 1;
  const double lowest = a3::positions(view.state()).row(1).minCoeff();
  std::printf("t = %g s, lowest point y = %.3f\n", view.time(), lowest);
  const bool hangs = lowest < -0.5 && lowest > -1.5;  // pins at y = 1, the cloth 2 long
  std::printf("%s\n", hangs ? "ok" : "not hanging");
  return hangs ? 0 : 1;
}
