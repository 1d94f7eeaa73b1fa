include(GoogleTest)

# The small models and helpers the engine's tests share, compiled once.
add_library(swish_test_models STATIC engine/test_models.cpp)
target_link_libraries(swish_test_models PUBLIC swish_engine PRIVATE swish_flags)

# Tests mirror the sources: tests/engine/X_test.cpp tests engine/X.cpp.
add_executable(swish_engine_tests
  engine/integrators/integrators_test.cpp
  engine/integrators/explicit_rk_test.cpp
  engine/contacts/ball_ball_test.cpp
  engine/contacts/ground_contacts_test.cpp
  engine/contacts/ball_net_test.cpp engine/contacts/net_contacts_test.cpp engine/contacts/friction_energy_test.cpp
  engine/contacts/sweep_test.cpp engine/contacts/net_passage_test.cpp engine/contacts/obstacle_test.cpp engine/contacts/obstacle_contacts_test.cpp
  engine/hoop_shots_test.cpp
  engine/net_builder_test.cpp engine/net_mesh_test.cpp engine/net_shapes_test.cpp
  engine/stable_step_test.cpp
  engine/monitor_test.cpp
  engine/simulation_test.cpp
  engine/strain_limit_test.cpp
  engine/rest_test.cpp
  engine/derivative_test.cpp
  engine/energy_test.cpp
  engine/model_test.cpp
  engine/state_test.cpp
  engine/integrators/implicit_euler_test.cpp
  engine/integrators/local_global_test.cpp
  engine/solvers/global_matrix_test.cpp
  engine/thrower_test.cpp
  engine/effects/wind_test.cpp
  engine/effects/magnus_test.cpp
  engine/effects/cell_wind_test.cpp
  scene/scene_loader_test.cpp
  scene/net_reader_test.cpp scene/shots_test.cpp
  scene/scene_keys_test.cpp
  scene/starter_test.cpp
  scene/toml_guard_test.cpp)
target_link_libraries(swish_engine_tests PRIVATE swish_test_models swish_scene GTest::gtest GTest::gtest_main swish_flags)
target_compile_definitions(swish_engine_tests PRIVATE SWISH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(swish_engine_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The thread pool and the step's bits whatever the thread count: its own
# program, the one CI's TSan stage builds and runs.
add_executable(swish_parallel_tests engine/parallel_test.cpp)
target_link_libraries(swish_parallel_tests PRIVATE swish_test_models swish_scene GTest::gtest GTest::gtest_main swish_flags)
target_compile_definitions(swish_parallel_tests PRIVATE SWISH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(swish_parallel_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The stability suite (scenes/hard/ x every integrator); each pair writes its
# cell of the README's table, which hard_cases.readme_table then checks. Its
# tests are the longest (long_rest under implicit Euler about 4 min): COST
# starts them first on a fresh clone, which has no timings of earlier runs,
# so that none is left to run alone at the end.
add_executable(swish_hard_cases_tests engine/hard_cases_test.cpp)
target_link_libraries(swish_hard_cases_tests PRIVATE swish_engine swish_scene GTest::gtest GTest::gtest_main swish_flags)
target_compile_definitions(swish_hard_cases_tests PRIVATE SWISH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set(HARD_CASES_DIR ${CMAKE_BINARY_DIR}/hard-cases)
gtest_discover_tests(swish_hard_cases_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT SWISH_HARD_CASES_DIR=${HARD_CASES_DIR} FIXTURES_SETUP hard_cases COST 1000
                                LABELS hard)
add_test(NAME hard_cases.readme_table
         COMMAND bash ${PROJECT_SOURCE_DIR}/tools/hard_cases_table.sh ${HARD_CASES_DIR} ${PROJECT_SOURCE_DIR}/README.md)
set_tests_properties(hard_cases.readme_table PROPERTIES FIXTURES_REQUIRED hard_cases LABELS hard)

# The through-the-net sweep (tools/through): a sample of its grid, every
# integrator and step (but the cases through_net.moving_net runs);
# `swish_through` runs the whole grid and prints its table.
add_test(NAME through_net.sample COMMAND swish_through ${CMAKE_CURRENT_SOURCE_DIR}/engine/data/flatnet.toml --every 24
                                         --except "r 0.05 m resting" --list)
# A ball must stay on its side of the net at every step's end, not only at
# the end: small fast balls slanting at knots, strings and diagonals (where
# the crossing test was blind), and the net blown up past a resting ball.
add_test(NAME through_net.small_fast COMMAND swish_through ${CMAKE_CURRENT_SOURCE_DIR}/engine/data/flatnet.toml
         --only "r 0.02 m at 200 m/s, 45 deg" --list)
add_test(NAME through_net.moving_net COMMAND swish_through ${CMAKE_CURRENT_SOURCE_DIR}/engine/data/flatnet.toml
         --only "r 0.05 m resting" --list)

add_executable(swish_render_tests
  render/renderer_test.cpp render/view_test.cpp render/camera_test.cpp render/camera_fit_test.cpp render/impostors_test.cpp
  render/shadow_rects_test.cpp render/shader_program_test.cpp render/gl_objects_test.cpp render/gl_context_test.cpp
  render/asset_import_test.cpp render/image_compare_test.cpp render/caption_test.cpp render/mesh_lod_test.cpp
  io/text_io_test.cpp io/png_io_test.cpp io/process_test.cpp)
target_link_libraries(swish_render_tests PRIVATE swish_render swish_scene swish_io GTest::gtest GTest::gtest_main swish_flags)
target_compile_definitions(swish_render_tests PRIVATE SWISH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(swish_render_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

add_executable(swish_tools_tests tools/accuracy_study_test.cpp tools/contact_measures_test.cpp tools/compare_test.cpp tools/snapshot_test.cpp)
target_link_libraries(swish_tools_tests PRIVATE swish_test_models swish_accuracy swish_compare swish_snapshot GTest::gtest GTest::gtest_main
                      swish_flags)
gtest_discover_tests(swish_tools_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The accuracy study of the reference basket at a reduced size, so that its
# plots are always produced.
add_test(NAME accuracy.basket_reduced COMMAND bash -c
         "rm -rf ${CMAKE_BINARY_DIR}/accuracy-basket && $<TARGET_FILE:swish> accuracy ${PROJECT_SOURCE_DIR}/scenes/basket.toml --seconds 0.2 --dt 2e-3,1e-3 --repeats 1 -o ${CMAKE_BINARY_DIR}/accuracy-basket && test -s ${CMAKE_BINARY_DIR}/accuracy-basket/work_precision.png && test -s ${CMAKE_BINARY_DIR}/accuracy-basket/convergence.png && test -s ${CMAKE_BINARY_DIR}/accuracy-basket/contact.png && test -s ${CMAKE_BINARY_DIR}/accuracy-basket/contact_work_precision.png && test -s ${CMAKE_BINARY_DIR}/accuracy-basket/iterations.png && test -s ${CMAKE_BINARY_DIR}/accuracy-basket/implicit_iterations.png && grep -q Through.contact ${CMAKE_BINARY_DIR}/accuracy-basket/table.md && grep -q implicit_euler ${CMAKE_BINARY_DIR}/accuracy-basket/runs.csv")

# The command line: exit codes, messages, nothing written on bad input.
add_test(NAME cli.swish COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/swish_cli_test.sh
         $<TARGET_FILE:swish> ${PROJECT_SOURCE_DIR})

# cmake --install into a temporary prefix; the installed binary renders its
# installed examples from another folder, moved or not, and SWISH_DATA_DIR.
add_test(NAME cli.install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/install_test.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR})

# docs/scene-reference.md is the key table's current Markdown.
add_test(NAME cli.scene_reference COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/scene_reference_test.sh
         $<TARGET_FILE:swish> ${PROJECT_SOURCE_DIR})

# Trajectories read by Python's csv module against free flight's closed form.
add_test(NAME cli.trajectory COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/trajectory_test.sh $<TARGET_FILE:swish>
         ${PROJECT_SOURCE_DIR})

# The command line's rules across subcommands.
add_test(NAME cli.consistency COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/consistency_test.sh $<TARGET_FILE:swish>
         ${PROJECT_SOURCE_DIR})

# swish new: the starters run and catch their balls.
add_test(NAME cli.new COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/new_test.sh $<TARGET_FILE:swish>)

# --gl auto with OSMesa made unavailable: EGL, the same bytes.
add_test(NAME cli.gl_auto COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/gl_auto_test.sh $<TARGET_FILE:swish>
         ${PROJECT_SOURCE_DIR})
add_test(NAME cli.llvmpipe_env COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/llvmpipe_env_test.sh $<TARGET_FILE:swish>
         ${PROJECT_SOURCE_DIR})

# cpack -G DEB: the package's dependencies and files, unpacked and run.
add_test(NAME cli.deb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/deb_test.sh ${CMAKE_CPACK_COMMAND} ${CMAKE_BINARY_DIR})

# The README's commands as a user types them (tests/cli/readme_test.sh says
# what it shortens).
add_test(NAME cli.readme COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/readme_test.sh
         $<TARGET_FILE:swish> ${PROJECT_SOURCE_DIR})
# The same for docs/nets.md ("Write your own net").
add_test(NAME cli.doc_nets COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/readme_test.sh
         $<TARGET_FILE:swish> ${PROJECT_SOURCE_DIR} docs/nets.md)

# swish compare end to end (the binary, ffmpeg, GNU parallel): one process,
# since its tests share one comparison.
add_executable(swish_compare_tests cli/compare_end_to_end_test.cpp)
target_link_libraries(swish_compare_tests PRIVATE swish_render swish_io GTest::gtest GTest::gtest_main swish_flags)
target_compile_definitions(swish_compare_tests PRIVATE SWISH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SWISH_BINARY="$<TARGET_FILE:swish>")
add_dependencies(swish_compare_tests swish)
add_test(NAME compare.end_to_end COMMAND swish_compare_tests)

# Snapshot tests: the project's own frames against baselines in
# tests/snapshots, declared as a user's project declares its own
# (cmake/SwishSnapshot.cmake; update them with SWISH_UPDATE_SNAPSHOTS=1 ctest -R snapshot).
set(SNAP ${CMAKE_CURRENT_SOURCE_DIR}/snapshots)
set(BASKET ${PROJECT_SOURCE_DIR}/scenes/basket.toml)
swish_add_snapshot_test(NAME snapshot.basket SCENE ${BASKET} BASELINE ${SNAP}/basket FRAMES 4 7 150)
foreach(kind structural shear bending)
  swish_add_snapshot_test(NAME snapshot.${kind}_alone SCENE ${BASKET} BASELINE ${SNAP}/${kind} FRAMES 0
                          SET render.draw_structural=false render.draw_knots=false render.draw_${kind}=true
                              camera.eye_m=[5.5,3.5,5.5])
endforeach()
# The comparison can fail and says why: a moved camera is the picture, a
# changed rest speed the physics; sizes, fps, reports, JUnit, updates and
# alternatives on copies of a baseline. It never updates the project's
# baselines (tests/cli/snapshot_test.sh runs with SWISH_UPDATE_SNAPSHOTS unset).
add_test(NAME cli.snapshot COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/snapshot_test.sh $<TARGET_FILE:swish>
         ${PROJECT_SOURCE_DIR})

# A project of a user's kind (examples/snapshot-project) configured against
# the installed swish through find_package(swish), its snapshot tests run.
add_test(NAME cli.example_snapshot_project COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/example_project_test.sh
         ${CMAKE_COMMAND} ${CMAKE_CTEST_COMMAND} ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})

# Fuzz harnesses: every input that ever crashed one (tests/fuzz/regressions/)
# and the shipped scenes, run as an ordinary test in every build; with
# SWISH_FUZZ (clang) the harnesses are also built as libFuzzer programs.
# The snapshot harness reads what a baseline folder holds (manifest.json, state files).
set(FUZZ_LIBS_scene swish_scene)
set(FUZZ_LIBS_set swish_scene)
set(FUZZ_LIBS_snapshot swish_snapshot)
foreach(harness scene set snapshot)
  add_executable(swish_fuzz_${harness}_regressions fuzz/${harness}_fuzz.cpp fuzz/regressions_main.cpp)
  target_link_libraries(swish_fuzz_${harness}_regressions PRIVATE ${FUZZ_LIBS_${harness}} swish_flags)
  target_compile_definitions(swish_fuzz_${harness}_regressions PRIVATE SWISH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(SWISH_FUZZ)
    add_executable(swish_fuzz_${harness} fuzz/${harness}_fuzz.cpp)
    target_link_libraries(swish_fuzz_${harness} PRIVATE ${FUZZ_LIBS_${harness}} swish_flags)
    target_link_options(swish_fuzz_${harness} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(swish_fuzz_${harness} PRIVATE SWISH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endforeach()
add_test(NAME fuzz.scene_regressions COMMAND swish_fuzz_scene_regressions
         ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/scene ${PROJECT_SOURCE_DIR}/scenes)
add_test(NAME fuzz.set_regressions COMMAND swish_fuzz_set_regressions ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/set)
add_test(NAME fuzz.snapshot_regressions COMMAND swish_fuzz_snapshot_regressions
         ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/snapshot ${CMAKE_CURRENT_SOURCE_DIR}/snapshots)

# The bad-input suite: one test per class of what a hostile or careless user
# can type (tests/cli/bad_input_test.sh says what each asserts).
set(SWISH_BAD_INPUT_CLASSES sizes work numbers gl_limits assets signals kills outputs faults loader files set_blame
                            mistakes asset_places starts nets cli)
foreach(class ${SWISH_BAD_INPUT_CLASSES})
  add_test(NAME bad_input.${class} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input_test.sh
           $<TARGET_FILE:swish> ${PROJECT_SOURCE_DIR} ${class})
endforeach()
# The signal timings need the cores to themselves.
set_tests_properties(bad_input.signals PROPERTIES RUN_SERIAL TRUE)
# Under ASan: these run the real binary, whose GL (llvmpipe) keeps threads of
# its own to the end, and LeakSanitizer's pass at exit once failed to stop
# them ("LeakSanitizer has encountered a fatal error", exit 1 for a run that
# exited 3): its known, unresolved flake of failing to suspend a process's
# threads at exit (google/sanitizers#1353, #723), which ~100 runs of a binary
# with live llvmpipe threads hit now and then. ASan and UBSan still check
# every case; leaks are checked by the other tests.
if(SWISH_SANITIZE MATCHES "address")
  list(TRANSFORM SWISH_BAD_INPUT_CLASSES PREPEND bad_input. OUTPUT_VARIABLE bad_input_tests)
  set_tests_properties(${bad_input_tests} cli.snapshot PROPERTIES ENVIRONMENT_MODIFICATION
                       "ASAN_OPTIONS=string_append::detect_leaks=0")
endif()
# The longest of these start first (a fresh clone has no timings of earlier
# runs): under ASan cli.snapshot takes about a minute and bad_input.kills
# half of one, and either left to the end ran alone on one core.
set_tests_properties(cli.snapshot bad_input.kills bad_input.outputs through_net.sample PROPERTIES COST 500)

# The state-hash table: every shipped scene under every integrator. A
# refactor leaves it as it is (tests/engine/state_hashes.sh --update after a
# change of the physics made on purpose). The table is GCC's Release build.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT SWISH_SANITIZE)
  add_test(NAME state_hashes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/engine/state_hashes.sh $<TARGET_FILE:swish>)
endif()

# Videos by extension, alone or beside PNGs, and the default quality's PSNR.
add_test(NAME cli.video COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/video_test.sh $<TARGET_FILE:swish>
         ${PROJECT_SOURCE_DIR})

# Labels, for choosing what to run: unit (the libraries' GoogleTest programs
# and the fuzz regressions: ctest -L unit, about a minute, is the inner
# loop), hard (the stability suite), snapshot (frames against baselines,
# cmake/SwishSnapshot.cmake) and end_to_end (every other test: the binary,
# the tools, the install and the package). CI runs them all.
set_tests_properties(fuzz.scene_regressions fuzz.set_regressions fuzz.snapshot_regressions PROPERTIES LABELS unit)
get_property(swish_tests DIRECTORY PROPERTY TESTS)
foreach(t ${swish_tests})
  get_test_property(${t} LABELS labels)
  if(NOT labels)
    set_tests_properties(${t} PROPERTIES LABELS end_to_end)
  endif()
endforeach()
