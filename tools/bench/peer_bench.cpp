// swish_peer_bench: the peer net (scenes/peer_net.toml: a 1 m square net of
// N x N knots, border pinned, 0.5 kg, a 1 kg ball of radius 0.1 m let go
// 0.5 m above it, 3 s) under Bullet's soft body and under swish, alternating
// in one run, one thread each; the minimum wall time of the rounds counts.
// Built only when libbullet-dev is installed (tools/CMakeLists.txt).
//
//   swish_peer_bench [--rounds 3] [--seconds 3] [--sizes 64,128] [--markdown FILE]
//
// Per run: steps per wall second, simulated seconds per wall second, its
// ratio to Bullet's on the same net, whether the ball was held (its centre
// never below the net's lowest knot) and where its bottom rests at the end
// against the net's plane (y = 1 m).

#include <BulletSoftBody/btDefaultSoftBodySolver.h>
#include <BulletSoftBody/btSoftBodyHelpers.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>
#include <BulletSoftBody/btSoftRigidDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "engine/parallel.hpp"
#include "engine/simulation.hpp"
#include "scene/scene_loader.hpp"

namespace {

constexpr double kPlaneY = 1.0, kRadius = 0.1, kEpsilon = 0.005;
// The cap on iterations a step where a tolerance stops them.
constexpr int kMostIterations = 3000;

// Bullet's scalar (float in Debian's libbullet-dev) from a double.
btScalar bt(double v) { return static_cast<btScalar>(v); }

struct Outcome {
  double wall_s = std::numeric_limits<double>::infinity();
  double simulated_s = 0.0;
  long steps = 0;
  bool held = true;
  double lowest_margin_m = std::numeric_limits<double>::infinity();  // ball centre above the lowest knot, least
  double bottom_below_plane_m = 0.0;                                 // at the end
  std::string stopped;                                               // swish's monitor, if it stopped the run
};

struct Config {
  std::string engine;  // "Bullet" or "swish"
  int n = 64;
  double dt_s = 0.001;
  int iterations = 0;        // Bullet: position iterations; swish: local-global iterations (at most, with a tolerance)
  int anderson = 0;          // swish: Anderson's window (0: Chebyshev in steps without a ball, as by default)
  double tolerance_m = 0.0;  // swish: the iterations' tolerance (0: all of them run)
  std::string label() const {
    std::ostringstream o;
    o << engine << " " << n << "x" << n << " dt "
      << (dt_s < 0.01 ? std::to_string(dt_s).substr(0, 5)
                      : "1/" + std::to_string(static_cast<int>(std::lround(1.0 / dt_s))));
    if (tolerance_m > 0.0)
      o << ", tolerance " << tolerance_m * 1e3 << " mm (at most " << iterations << " iterations)";
    else
      o << ", " << iterations << (engine == "Bullet" ? " position iterations" : " iterations");
    if (anderson > 0) o << ", Anderson " << anderson;
    return o.str();
  }
};

Outcome run_bullet(const Config& c, double seconds) {
  btSoftBodyRigidBodyCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDefaultSoftBodySolver soft_solver;
  btSoftRigidDynamicsWorld world(&dispatcher, &broadphase, &solver, &config, &soft_solver);
  world.setGravity(btVector3(0, bt(-9.8), 0));
  btSoftBodyWorldInfo& info = world.getWorldInfo();
  info.m_gravity = btVector3(0, bt(-9.8), 0);
  info.m_sparsesdf.Initialize();

  btStaticPlaneShape ground_shape(btVector3(0, 1, 0), 0);
  btRigidBody ground(btRigidBody::btRigidBodyConstructionInfo(0, nullptr, &ground_shape));
  world.addRigidBody(&ground);

  const double h = 0.5;
  const btScalar plane = bt(kPlaneY), lo = bt(-h), hi = bt(h);
  btSoftBody* net =
      btSoftBodyHelpers::CreatePatch(info, btVector3(lo, plane, lo), btVector3(hi, plane, lo), btVector3(lo, plane, hi),
                                     btVector3(hi, plane, hi), c.n, c.n, 0, true);
  // As the issue measured it: position iterations, full linear stiffness,
  // bending constraints two links apart (swish's bending springs), no extra
  // damping, and the collision margin at the scene's epsilon (Bullet's
  // default of 0.25 m holds the ball a quarter metre above the net).
  net->m_cfg.piterations = c.iterations;
  net->m_cfg.collisions = btSoftBody::fCollision::SDF_RS;
  net->m_materials[0]->m_kLST = 1.0;
  net->generateBendingConstraints(2, net->m_materials[0]);
  net->getCollisionShape()->setMargin(bt(kEpsilon));
  net->setTotalMass(0.5);
  for (int y = 0; y < c.n; ++y)
    for (int x = 0; x < c.n; ++x)
      if (x == 0 || y == 0 || x == c.n - 1 || y == c.n - 1) net->setMass(y * c.n + x, 0);
  world.addSoftBody(net);

  btSphereShape ball_shape(bt(kRadius));
  btVector3 inertia;
  ball_shape.calculateLocalInertia(1.0, inertia);
  btDefaultMotionState motion(btTransform(btQuaternion::getIdentity(), btVector3(0, bt(kPlaneY + 0.5 + kRadius), 0)));
  btRigidBody ball(btRigidBody::btRigidBodyConstructionInfo(1.0, &motion, &ball_shape, inertia));
  ball.setActivationState(DISABLE_DEACTIVATION);
  world.addRigidBody(&ball);

  Outcome o;
  const long steps = std::lround(seconds / c.dt_s);
  const auto start = std::chrono::steady_clock::now();
  double lowest_margin = std::numeric_limits<double>::infinity();
  for (long k = 0; k < steps; ++k) {
    world.stepSimulation(static_cast<btScalar>(c.dt_s), 0);
    double lowest = std::numeric_limits<double>::infinity();
    for (int i = 0; i < net->m_nodes.size(); ++i)
      lowest = std::min(lowest, static_cast<double>(net->m_nodes[i].m_x.y()));
    lowest_margin = std::min(lowest_margin, static_cast<double>(ball.getWorldTransform().getOrigin().y()) - lowest);
  }
  o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  o.steps = steps;
  o.simulated_s = static_cast<double>(steps) * c.dt_s;
  o.lowest_margin_m = lowest_margin;
  o.held = lowest_margin > 0.0;
  o.bottom_below_plane_m = kPlaneY - (ball.getWorldTransform().getOrigin().y() - kRadius);
  world.removeSoftBody(net);
  delete net;
  world.removeRigidBody(&ball);
  world.removeRigidBody(&ground);
  info.m_sparsesdf.GarbageCollect();
  return o;
}

Outcome run_swish(const Config& c, double seconds) {
  const swish::Scene sc = swish::load_scene(
      std::string(SWISH_SOURCE_DIR) + "/scenes/peer_net.toml",
      {"simulation.integrator=local_global", "simulation.dt_s=" + std::to_string(c.dt_s),
       "simulation.iterations=" + std::to_string(c.iterations), "simulation.anderson=" + std::to_string(c.anderson),
       "simulation.tolerance_m=" + std::to_string(c.tolerance_m),
       "net.points=[" + std::to_string(c.n) + "," + std::to_string(c.n) + "]"});
  const swish::Model& m = sc.model;
  swish::State s = swish::initial_state(m);
  swish::Simulation sim(m, s);
  Outcome o;
  double lowest_margin = std::numeric_limits<double>::infinity();
  const auto start = std::chrono::steady_clock::now();
  try {
    while (s.t_s < seconds - 0.5 * m.dt_s) {
      sim.step(s);
      if (s.n_balls() > 0) lowest_margin = std::min(lowest_margin, s.bx(1, 0) - s.x.row(1).minCoeff());
    }
  } catch (const swish::InstabilityError& e) {
    o.stopped = e.what();
  }
  o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  o.steps = static_cast<long>(s.steps);
  o.simulated_s = s.t_s;
  o.lowest_margin_m = lowest_margin;
  o.held = o.stopped.empty() && lowest_margin > 0.0;
  o.bottom_below_plane_m = s.n_balls() > 0 ? kPlaneY - (s.bx(1, 0) - kRadius) : 0.0;
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  int rounds = 3;
  double seconds = 3.0;
  std::vector<int> sizes{64, 128};
  std::string markdown;
  CLI::App app{"Bullet's soft body against swish's local-global on the peer net, alternating, one thread each"};
  app.add_option("--rounds", rounds, "rounds of every configuration; the minimum wall time counts")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--seconds", seconds, "simulated seconds per run")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--sizes", sizes, "knots per side, comma-separated")
      ->delimiter(',')
      ->check(CLI::Range(2, 1024))
      ->capture_default_str();
  app.add_option("--markdown", markdown, "also write the table to this file");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help: 0; bad input: 2, as swish's own
  }
  swish::set_thread_count(1);
  std::vector<Config> configs;
  for (int n : sizes) {
    configs.push_back({"Bullet", n, 0.001, 4});
    configs.push_back({"Bullet", n, 0.001, 10});
    for (double dt : {1.0 / 60.0, 1.0 / 30.0}) {
      for (int it : {1, 2, 3, 5, 10}) configs.push_back({"swish", n, dt, it});
      for (double tol : {1e-3, 3e-4}) configs.push_back({"swish", n, dt, kMostIterations, 5, tol});
    }
  }
  std::vector<Outcome> best(configs.size());
  for (int r = 0; r < rounds; ++r)
    for (std::size_t k = 0; k < configs.size(); ++k) {
      const Outcome o =
          configs[k].engine == "Bullet" ? run_bullet(configs[k], seconds) : run_swish(configs[k], seconds);
      if (o.wall_s < best[k].wall_s) best[k] = o;
      std::cerr << "round " << r + 1 << "/" << rounds << ": " << configs[k].label() << ": " << o.wall_s << " s\n";
    }
  std::ostringstream t;
  t << "| engine, net, step, iterations | steps/s | simulated s per wall s | against Bullet (4 iterations) | ball held "
       "| "
       "ball's bottom below the plane at the end (m) |\n| --- | ---: | ---: | ---: | --- | ---: |\n"
    << std::setprecision(3);
  for (std::size_t k = 0; k < configs.size(); ++k) {
    double bullet = 0.0;
    for (std::size_t j = 0; j < configs.size(); ++j)
      if (configs[j].engine == "Bullet" && configs[j].n == configs[k].n && configs[j].iterations == 4)
        bullet = best[j].simulated_s / best[j].wall_s;
    const Outcome& o = best[k];
    const double rate = o.simulated_s / o.wall_s;
    t << "| " << configs[k].label() << " | " << std::lround(static_cast<double>(o.steps) / o.wall_s) << " | " << rate
      << " | " << rate / bullet << "x | "
      << (o.held ? "yes" : (o.stopped.empty() ? "no: through" : "stopped: " + o.stopped.substr(0, 60))) << " | "
      << o.bottom_below_plane_m << " |\n";
  }
  std::cout << t.str();
  if (!markdown.empty()) std::ofstream(markdown) << t.str();
  return 0;
}
