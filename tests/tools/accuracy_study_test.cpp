// The accuracy study's own logic, on a spring whose solution is known.

#include "tools/accuracy/accuracy_study.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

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

// The plots' script names its files relative to its folder (the folder can
// be moved and redrawn), and gnuplot runs without a shell: a folder or a
// title with quotes and spaces is drawn like any other.
TEST(AccuracyStudy, PlotsAnyFolderNameAndTheScriptMovesWithIt) {
  const Model m = test::one_spring(1.0, 40.0, 0.4, 1.0, 0.1);
  StudySpec spec = spring_spec();
  spec.integrators = {Integrator::kSymplecticEuler, Integrator::kImplicitEuler};
  spec.dts_s = {2e-3, 1e-3};
  spec.seconds = 0.2;
  const Study st = run_study(m, spec);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("swish plots 'quoted' " + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  write_plots(st, "it's a \"spring\"", dir.string());
  for (const char* png : {"work_precision.png", "convergence.png", "contact.png", "contact_work_precision.png"})
    EXPECT_GT(std::filesystem::file_size(dir / png), 1000u) << png;
  std::ifstream in(dir / "plots.gp");
  const std::string script((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(script.find(dir.string()), std::string::npos) << script;
  std::filesystem::remove_all(dir);
}

// The iterations knob: local-global at a fixed step for each count, plain
// and Chebyshev. On a chain that swings (its springs turn, so one iteration
// is not the step) more iterations come nearer the reference, and the CSV
// names each run's count.
TEST(AccuracyStudy, TheIterationsKnobMeasuresLocalGlobalPerCount) {
  Eigen::Matrix3Xd x(3, 6);
  for (int i = 0; i < 6; ++i) x.col(i) = Eigen::Vector3d(0.1 * i, 1.0, 0.0);
  Model m = test::particles(x, 0.05, {Effect::kGravity, Effect::kSprings, Effect::kDampers});
  m.pinned[0] = 1;
  for (int i = 0; i + 1 < 6; ++i) {
    m.springs[0].i.push_back(i);
    m.springs[0].j.push_back(i + 1);
    m.springs[0].rest_m.push_back(0.1);
  }
  m.springs[0].stiffness_n_m = 500.0;
  m.springs[0].damper_n_s_m = 0.5;
  m.finalize();
  StudySpec spec;
  spec.integrators = {Integrator::kLocalGlobal};
  spec.dts_s = {1e-2};
  spec.seconds = 0.5;
  spec.repeats = 1;
  spec.knob_iterations = {1, 4, 32};
  spec.knob_dt_s = 1e-2;
  const Study st = run_study(m, spec);
  ASSERT_EQ(st.knob.size(), 9u);
  for (const accuracy::Run& r : st.knob) {
    EXPECT_TRUE(r.stable) << r.iterations;
    EXPECT_EQ(r.integrator, Integrator::kLocalGlobal);
  }
  EXPECT_EQ(st.knob[0].iterations, 1);
  EXPECT_FALSE(st.knob[0].chebyshev);
  EXPECT_TRUE(st.knob[3].chebyshev);
  EXPECT_LT(st.knob[2].rms_end_m, st.knob[0].rms_end_m) << "32 iterations against 1";
  EXPECT_LT(st.knob[5].rms_end_m, st.knob[3].rms_end_m) << "Chebyshev: 32 iterations against 1";
  // Then n substeps of one iteration: the step over n.
  for (int k = 0; k < 3; ++k) {
    const accuracy::Run& r = st.knob[static_cast<std::size_t>(6 + k)];
    EXPECT_TRUE(r.substepping);
    EXPECT_FALSE(st.knob[static_cast<std::size_t>(k)].substepping);
    EXPECT_EQ(r.substeps, r.iterations);
    EXPECT_EQ(r.iterations, st.knob[static_cast<std::size_t>(k)].iterations);
    EXPECT_NEAR(r.dt_s, 1e-2 / r.iterations, 1e-12);
  }
  EXPECT_LT(st.knob[8].rms_end_m, st.knob[6].rms_end_m) << "32 substeps against 1";
  const std::string csv = ::testing::TempDir() + "/knob.csv";
  write_csv(st, csv);
  std::ifstream in(csv);
  std::string line, all;
  std::getline(in, line);
  EXPECT_NE(line.find(",iterations,chebyshev"), std::string::npos) << line;
  while (std::getline(in, line)) all += line + "\n";
  EXPECT_NE(all.find(",32,1,"), std::string::npos) << all;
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
  spec.max_refinements = 0;    // and not refined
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
