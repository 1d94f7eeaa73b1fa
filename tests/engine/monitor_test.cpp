// The stability monitor: it stops the reference explosion with a
// diagnosis, and stops non-finite values and speeds past its bound.

#include "engine/monitor.hpp"

#include <gtest/gtest.h>

#include "engine/simulation.hpp"
#include "scene/scene_loader.hpp"
#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

const std::string kBasket = std::string(SWISH_SOURCE_DIR) + "/scenes/basket.toml";

TEST(StabilityMonitor, StopsTheReferenceExplosionWithADiagnosis) {
  const Scene sc = load_scene(kBasket, {"net.structural.damper_n_s_m=150"});
  State s = initial_state(sc.model);
  Simulation sim(sc.model, s);
  try {
    sim.run_until(s, 2.0);
    FAIL() << "the run should have been stopped";
  } catch (const InstabilityError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("explicit_euler"), std::string::npos) << what;
    EXPECT_NE(what.find("damper 150"), std::string::npos) << what;
    EXPECT_NE(what.find("particles of 0.2 kg"), std::string::npos) << what;
    EXPECT_NE(what.find("dt_s below"), std::string::npos) << what;
    EXPECT_LT(e.t_s, 1.0);
    EXPECT_GT(e.t_s, 0.0);
  }
}

TEST(StabilityMonitor, StopsNonFiniteValues) {
  Model m = test::one_spring(0.2, 2500.0, 0.0, 1.0, 0.1);
  State s = initial_state(m);
  Simulation sim(m, s);
  s.v(0, 1) = std::nan("");
  EXPECT_THROW(sim.step(s), InstabilityError);
}

TEST(StabilityMonitor, StopsSpeedsAboveTheBound) {
  Model m = test::one_spring(0.2, 2500.0, 0.0, 1.0, 0.1);
  m.monitor.max_speed_m_s = 10.0;
  State s = initial_state(m);
  Simulation sim(m, s);
  s.v(1, 1) = 11.0;
  EXPECT_THROW(sim.step(s), InstabilityError);
}

}  // namespace
}  // namespace swish
