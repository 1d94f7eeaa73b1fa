// The accuracy study's own logic, on a spring whose solution is known.

#include "tools/accuracy/accuracy_study.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/engine/test_models.hpp"

namespace swish::accuracy {
namespace {

StudySpec spring_spec() {
  StudySpec spec;
  spec.integrators = test::all_integrators();
  spec.dts_s = {4e-3, 2e-3, 1e-3, 5e-4};
  spec.seconds = 1.0;
  spec.repeats = 1;
  return spec;
}

TEST(AccuracyStudy, MeasuresEachIntegratorsOrderOnASpring) {
  // m x'' = -k x - c x', w = 6.3 rad/s, lightly damped: smooth, no contact.
  const Model m = test::one_spring(1.0, 40.0, 0.4, 1.0, 0.1);
  const Study st = run_study(m, spring_spec());
  EXPECT_TRUE(st.reference_converged) << st.reference_check_m;
  const double expected[] = {1, 1, 2, 4, 1, 1};  // local-global is implicit Euler, converged or not
  for (int i = 0; i < kIntegratorCount; ++i) {
    const double order = fitted_order(st, static_cast<Integrator>(i));
    EXPECT_NEAR(order, expected[i], 0.3) << integrator_name(static_cast<Integrator>(i));
  }
  // Cost is counted: RK4 evaluates the derivative four times a step.
  for (const accuracy::Run& r : st.runs)
    if (r.integrator == Integrator::kRK4) {
      EXPECT_NEAR(r.evaluations_per_s, 4.0 / r.dt_s, 1e-6 / r.dt_s);
    }
}

TEST(AccuracyStudy, ReportsAnUnstableCombination) {
  // Explicit Euler on a stiff undamped spring gains energy at any step.
  const Model m = test::one_spring(0.2, 1e5, 0.0, 1.0, 0.01);
  StudySpec spec = spring_spec();
  spec.integrators = {Integrator::kExplicitEuler, Integrator::kRK4};
  spec.dts_s = {1e-2};
  spec.reference_dt_s = 2e-5;
  const Study st = run_study(m, spec);
  ASSERT_EQ(st.runs.size(), 2u);
  EXPECT_FALSE(st.runs[0].stable);
  EXPECT_GT(st.runs[0].stopped_at_s, 0.0);
  EXPECT_NE(st.runs[0].message.find("explicit_euler"), std::string::npos) << st.runs[0].message;
}

TEST(AccuracyStudy, TheReferenceCheckFailsWhenTheReferenceIsTooCoarse) {
  const Model m = test::one_spring(1.0, 40.0, 0.4, 1.0, 0.1);
  StudySpec spec = spring_spec();
  spec.integrators = {Integrator::kRK4};
  spec.reference_dt_s = 5e-3;  // coarser than the runs it should judge
  const Study st = run_study(m, spec);
  EXPECT_FALSE(st.reference_converged);
}

TEST(AccuracyStudy, ParsesStepsAsListsAndHalfDecades) {
  const auto range = parse_dts("1e-2:1e-4");
  ASSERT_EQ(range.size(), 5u);
  EXPECT_DOUBLE_EQ(range[0], 1e-2);
  EXPECT_NEAR(range[1], 1e-2 / std::sqrt(10.0), 1e-15);
  EXPECT_NEAR(range[4], 1e-4, 1e-15);
  EXPECT_EQ(parse_dts("0.01,0.002").size(), 2u);
  EXPECT_THROW(parse_dts("fast"), std::invalid_argument);
  EXPECT_THROW(parse_dts("1e-4:1e-2"), std::invalid_argument);
  EXPECT_THROW(parse_dts("0.01,-1"), std::invalid_argument);
}

}  // namespace
}  // namespace swish::accuracy
