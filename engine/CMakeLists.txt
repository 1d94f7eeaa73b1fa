# The physics: Eigen, and CHOLMOD (SuiteSparse) behind the local-global
# step's factor only, so a stray include of anything else fails the build.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
add_library(swish_engine STATIC
  model.cpp
  state.cpp
  net_builder.cpp
  net_mesh.cpp
  net_shapes.cpp
  derivative.cpp
  contacts/collisions.cpp
  contacts/ground_contacts.cpp
  contacts/ball_ball.cpp
  contacts/ball_frame.cpp
  contacts/obstacle.cpp
  contacts/obstacle_contacts.cpp
  contacts/ball_net.cpp
  contacts/sweep.cpp
  contacts/keep_sides.cpp
  contacts/contact_response.cpp
  integrators/integrators.cpp
  integrators/explicit_rk.cpp
  integrators/implicit_euler.cpp
  integrators/local_global.cpp
  solvers/pcg.cpp
  solvers/global_matrix.cpp
  contacts/implicit_holds.cpp
  contacts/held_friction.cpp
  contacts/global_holds.cpp
  energy.cpp
  thrower.cpp
  parallel.cpp
  stable_step.cpp
  monitor.cpp
  probe.cpp
  simulation.cpp
  strain_limit.cpp
  limits.cpp
  contacts/net_contacts.cpp
  contacts/net_passage.cpp
  effects/effect.cpp
  effects/registry.cpp
  effects/gravity.cpp
  effects/spring_pass.cpp
  effects/springs.cpp
  effects/dampers.cpp
  effects/air_drag.cpp
  effects/wind.cpp
  effects/magnus.cpp
  effects/cell_wind.cpp
  effects/net_ground.cpp
  effects/ball_ground.cpp)
target_include_directories(swish_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swish_engine PUBLIC Eigen3::Eigen PRIVATE Threads::Threads swish_flags ${CHOLMOD_LIBRARY}
                                                                 ${SUITESPARSECONFIG_LIBRARY})
set_source_files_properties(solvers/global_matrix.cpp PROPERTIES INCLUDE_DIRECTORIES ${CHOLMOD_INCLUDE_DIR})

