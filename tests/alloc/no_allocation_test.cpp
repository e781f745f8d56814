// No heap allocation inside takeStep once the scratch buffers are sized, also in a step that
// fails.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "a3/parallel.h"
#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "parallel/parallel_for.h"
#include "projections/floor_collider.h"
#include "projections/self_collision.h"
#include "projections/sphere_collider.h"
#include "scene/scene_builder.h"
#include "scene/scene_registry.h"
#include "steppers/implicit_euler.h"
#include "systems/cloth_system.h"
#include "systems/constrained_systems.h"
#include "thread_limit.h"

namespace {
std::atomic<long> gAllocations{0};
}

// GCC pairs the replaced operator new with std::free and warns; they do match here.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

// Counting replacements of the global allocation functions (this binary only).
void* operator new(std::size_t n) {
  ++gAllocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace a3 {
namespace {

class NoAllocation : public ::testing::TestWithParam<char> {};

TEST_P(NoAllocation, InTakeStepOnTheCloth) {
  ClothSystem cloth;
  auto stepper = findStepper(GetParam())->make();
  const double h = 1e-3;
  for (int k = 0; k < 3; ++k) stepper->takeStep(cloth, h);  // sizes the scratch buffers
  const long before = gAllocations.load();
  for (int k = 0; k < 20; ++k) stepper->takeStep(cloth, h);
  EXPECT_EQ(gAllocations.load() - before, 0) << "allocations in 20 steps";
}

TEST_P(NoAllocation, InASimulationStepWithTheSwingOn) {
  auto cloth = std::make_unique<ClothSystem>();
  cloth->swing().start(0.0);
  Simulation sim(std::move(cloth), findStepper(GetParam())->make(), 1e-3);
  sim.advance(3);
  const long before = gAllocations.load();
  sim.advance(20);
  EXPECT_EQ(gAllocations.load() - before, 0) << "allocations in 20 steps";
}

// The cloth falling onto the sphere and the floor, both with friction, in contact.
TEST_P(NoAllocation, InASimulationStepOfTheDrapeWithFriction) {
  SceneSpec spec = findScene("drape")->spec({});
  for (EffectSpec& e : spec.effects) {
    if (auto* sphere = std::any_cast<SphereParams>(&e.params)) sphere->friction = 0.5;
    if (auto* floor = std::any_cast<FloorParams>(&e.params)) floor->friction = 0.5;
  }
  spec.system.get_if<ClothParams>()->origin.y() = 0.6;  // just above the sphere's top, 0.53
  const double h = GetParam() == 'e' ? 1e-4 : 2e-3;
  Simulation sim(buildScene(spec).system, findStepper(GetParam())->make(), h);
  sim.advance(static_cast<long>(0.2 / h));  // onto the sphere
  const long before = gAllocations.load();
  sim.advance(20);
  EXPECT_EQ(gAllocations.load() - before, 0) << "allocations in 20 steps";
}

// The cloth of Baraff and Witkin's triangles (stretch, shear and bend with their dampers).
TEST_P(NoAllocation, InTakeStepOnTheTriangleCloth) {
  ClothSystem cloth(withTriangles(ClothParams{}));
  auto stepper = findStepper(GetParam())->make();
  const double h = 1e-4;
  for (int k = 0; k < 3; ++k) stepper->takeStep(cloth, h);  // sizes the scratch buffers
  const long before = gAllocations.load();
  for (int k = 0; k < 20; ++k) stepper->takeStep(cloth, h);
  EXPECT_EQ(gAllocations.load() - before, 0) << "allocations in 20 steps";
}

// A step whose linear solve gives up records why without allocating; the message is written
// when asked, after the step.
TEST(NoAllocation, WhenTheImplicitSolveStopsShort) {
  auto stepper = std::make_unique<ImplicitEuler>();
  ImplicitEuler& ie = *stepper;
  Simulation sim(std::make_unique<ClothSystem>(), std::move(stepper), 0.05);
  sim.advance(3);  // sizes the buffers; the cloth is then moving and bent: a real solve
  ie.setMaxIterations(1);
  const long before = gAllocations.load();
  EXPECT_EQ(sim.advance(5), 5);
  EXPECT_EQ(gAllocations.load() - before, 0) << "allocations in 5 steps";
  ASSERT_FALSE(ie.lastStep().converged);
  ASSERT_TRUE(sim.hasWarning());
  EXPECT_EQ(sim.warning()->rfind("step 8: implicit Euler: conjugate gradients stopped after 1 "
                                 "iterations",
                                 0),
            0u)
      << *sim.warning();
}

// The multigrid preconditioner allocates its hierarchy in the first step of a structure
// only; its refresh each step (coarse matrices, smoothers, the dense factorization of the last
// level) and its cycles reuse it.
TEST(NoAllocation, InImplicitEulerWithTheMultigridPreconditioner) {
  for (bool triangles : {false, true}) {
    ClothParams p = triangles ? withTriangles(ClothParams{}) : ClothParams{};
    p.n = 24;
    ClothSystem cloth(p);
    ImplicitEuler ie;
    ie.setPreconditioner(ImplicitEuler::Preconditioner::kMultigrid);
    for (int k = 0; k < 3; ++k) ie.takeStep(cloth, 1.0 / 60);
    ASSERT_GT(ie.multigrid().levels(), 1);
    const long before = gAllocations.load();
    for (int k = 0; k < 20; ++k) ie.takeStep(cloth, 1.0 / 60);
    EXPECT_EQ(gAllocations.load() - before, 0) << "allocations in 20 steps";
    EXPECT_TRUE(ie.lastStep().converged);
  }
}

TEST_P(NoAllocation, InTakeStepSplitOverThreads) {
  // 64 × 64: enough particles for the evaluation to split over two threads; the worker starts
  // when the cloth is finalized, and sizes its scratch (the springs' thread scratch) in its
  // first blocks of a force evaluation. So the warm-up evaluates the forces until the worker
  // has taken a few dozen of those blocks (on a busy machine the caller may take them all for a
  // while; a step's other split loops, implicit Euler's solve, need no thread scratch), then
  // steps to size the stepper's own buffers.
  const ThreadLimit two(2);
  ClothParams p = ClothParams::classic();
  p.n = 64;
  ClothSystem cloth(p);
  auto stepper = findStepper(GetParam())->make();
  const double h = 1e-4;
  const std::uint64_t start = workerBlocks();
  State dXdt;
  for (int k = 0; workerBlocks() < start + 40 && k < 20000; ++k)
    cloth.evalF(cloth.state(), cloth.time(), dXdt);
  ASSERT_GE(workerBlocks(), start + 40) << "the worker took no blocks of the evaluation";
  for (int k = 0; k < 10; ++k) stepper->takeStep(cloth, h);
  const long before = gAllocations.load();
  const std::uint64_t splits = splitLoops();
  for (int k = 0; k < 50; ++k) stepper->takeStep(cloth, h);
  const long allocations = gAllocations.load() - before;
  EXPECT_EQ(allocations, 0) << "allocations in 50 steps";
  EXPECT_GT(splitLoops(), splits) << "the steps split";
}

// Every constrained system, with the projection and the feedback terms on, under every
// stepper that steps rigid constraints.
TEST_P(NoAllocation, InASimulationStepOfEveryConstrainedSystem) {
  const StepperInfo& info = *findStepper(GetParam());
  if (!info.rigidConstraints) GTEST_SKIP() << info.name << " refuses rigid constraints";
  const DriftControl drift{50.0, 10.0, true};
  BeadParams bead;
  bead.drift = drift;
  RodPendulumParams rod;
  rod.drift = drift;
  DoublePendulumParams pendulum;
  pendulum.drift = drift;
  RodChainParams rope = RodChainParams::rope();
  rope.drift = drift;
  std::vector<std::unique_ptr<MechanicalSystem>> systems;
  systems.push_back(makeBead(bead));
  systems.push_back(makeRodPendulum(rod));
  systems.push_back(makeDoublePendulum(pendulum));
  systems.push_back(makeRodChain(rope));
  for (auto& system : systems) {
    const std::string name(system->name());
    Simulation sim(std::move(system), info.make(), 1e-3);
    sim.advance(3);
    const long before = gAllocations.load();
    EXPECT_EQ(sim.advance(20), 20) << sim.divergence().value_or("");
    EXPECT_EQ(gAllocations.load() - before, 0) << "allocations in 20 steps of " << name;
  }
}

TEST(NoAllocation, InASimulationStepOfTheHeapWhileItCollidesWithItself) {
  Scene scene = findScene("heap")->make(SceneOptions{});
  auto& sys = dynamic_cast<MechanicalSystem&>(*scene.system);
  const SelfCollision* sc = sys.findProjection<SelfCollision>();
  ASSERT_NE(sc, nullptr);
  Simulation sim(std::move(scene.system), findStepper(scene.solver)->make(), scene.stepSize);
  // Until it lands and folds (its lower edge reaches the floor after about 0.6 s).
  ASSERT_EQ(sim.advance(150), 150);
  int contacts = 0;
  const long before = gAllocations.load();
  for (int k = 0; k < 100; ++k) {
    ASSERT_TRUE(sim.step());
    const SelfCollision::Stats s = sc->lastStats();
    contacts += s.proximity + s.impacts;
  }
  EXPECT_EQ(gAllocations.load() - before, 0) << "allocations in 100 steps";
  EXPECT_GT(contacts, 0) << "no self-collision in those steps";
}

std::vector<char> allLetters() {
  std::vector<char> out;
  for (const StepperInfo& s : steppers()) out.push_back(s.letter);
  return out;
}

INSTANTIATE_TEST_SUITE_P(EveryStepper, NoAllocation, ::testing::ValuesIn(allLetters()),
                         [](const auto& info) { return std::string(1, info.param); });

}  // namespace
}  // namespace a3
