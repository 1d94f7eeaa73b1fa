# The accuracy study: a library, so that its logic has tests of its own.
add_library(swish_accuracy STATIC accuracy/accuracy_study.cpp accuracy/contact_measures.cpp)
target_link_libraries(swish_accuracy PUBLIC swish_engine PRIVATE swish_io swish_flags)

# The comparison's plan, layout and tiling: a library for the same reason.
find_package(nlohmann_json 3 REQUIRED)
add_library(swish_compare STATIC
  compare/labels.cpp compare/plan.cpp compare/results.cpp compare/layout.cpp compare/tables.cpp compare/tiling.cpp)
target_link_libraries(swish_compare PUBLIC swish_scene swish_frame_loop PRIVATE swish_io swish_flags)

# The loop that simulates a scene and draws its frames (render and snapshot).
add_library(swish_frame_loop STATIC frame_loop/frame_loop.cpp frame_loop/render_summary.cpp)
target_link_libraries(swish_frame_loop PUBLIC swish_render swish_scene PRIVATE swish_io nlohmann_json::nlohmann_json swish_flags)

# Snapshot baselines: their manifest and state files, the verdicts, the
# report images and JUnit XML (swish snapshot is a thin command over it).
add_library(swish_snapshot STATIC
  snapshot/state_copy.cpp snapshot/manifest.cpp snapshot/verdict.cpp snapshot/baseline_folder.cpp
  snapshot/report_image.cpp snapshot/junit.cpp)
target_link_libraries(swish_snapshot PUBLIC swish_engine swish_render swish_io PRIVATE swish_scene nlohmann_json::nlohmann_json swish_flags)

add_executable(swish
  swish/main.cpp
  swish/cmd_check.cpp
  swish/cmd_keys.cpp
  swish/cmd_new.cpp
  swish/cmd_simulate.cpp
  swish/cmd_render.cpp
  swish/cmd_snapshot.cpp
  swish/cmd_accuracy.cpp
  swish/progress.cpp
  swish/report.cpp
  swish/stop_signals.cpp
  swish/outputs.cpp
  swish/man_page.cpp
  swish/cmd_compare.cpp)
target_compile_definitions(swish PRIVATE SWISH_VERSION="${PROJECT_VERSION}")
# CLI11 is header-only: each file that includes it compiles the whole
# library again (6 s at -O2, 12 under ASan), so the command files are built
# in two unity groups (one per core) instead of one file each. A group's
# files share one translation unit: their file-local names must differ.
set_target_properties(swish PROPERTIES UNITY_BUILD ${SWISH_UNITY_CLI} UNITY_BUILD_MODE GROUP)
set_source_files_properties(swish/main.cpp swish/cmd_check.cpp swish/cmd_keys.cpp swish/cmd_new.cpp swish/man_page.cpp
                            swish/cmd_compare.cpp PROPERTIES UNITY_GROUP cli_a)
set_source_files_properties(swish/cmd_simulate.cpp swish/cmd_render.cpp swish/cmd_snapshot.cpp swish/cmd_accuracy.cpp
                            PROPERTIES UNITY_GROUP cli_b)
target_link_libraries(swish PRIVATE swish_engine swish_scene swish_render swish_io swish_frame_loop swish_accuracy swish_compare swish_snapshot CLI11::CLI11
                      nlohmann_json::nlohmann_json swish_flags)
# The binary lands at the top of the build tree: build/swish.
set_target_properties(swish PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# swish(1), from the same option definitions as --help (swish --man).
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/swish.1 COMMAND swish --man > ${CMAKE_BINARY_DIR}/swish.1.part
                   COMMAND ${CMAKE_COMMAND} -E rename ${CMAKE_BINARY_DIR}/swish.1.part ${CMAKE_BINARY_DIR}/swish.1
                   DEPENDS swish VERBATIM)
add_custom_target(swish_man ALL DEPENDS ${CMAKE_BINARY_DIR}/swish.1)
install(FILES ${CMAKE_BINARY_DIR}/swish.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

if(SWISH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(swish_bench bench/engine_bench.cpp)
  target_link_libraries(swish_bench PRIVATE swish_engine swish_scene benchmark::benchmark swish_flags)
  target_compile_definitions(swish_bench PRIVATE SWISH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(swish_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()

# The peer benchmark (issue 14): Bullet's soft body beside swish's
# local-global on the peer net, built only when libbullet-dev is installed.
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(BULLET QUIET IMPORTED_TARGET bullet)
endif()
if(BULLET_FOUND)
  add_executable(swish_peer_bench bench/peer_bench.cpp)
  target_link_libraries(swish_peer_bench PRIVATE swish_engine swish_scene PkgConfig::BULLET CLI11::CLI11 swish_flags)
  target_compile_definitions(swish_peer_bench PRIVATE SWISH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(swish_peer_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
else()
  message(STATUS "libbullet-dev not found: swish_peer_bench (Bullet beside swish) is not built")
endif()

add_executable(swish_render_bench bench/render_bench.cpp)
target_link_libraries(swish_render_bench PRIVATE swish_render swish_io swish_flags)
target_compile_definitions(swish_render_bench PRIVATE SWISH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(swish_render_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The through-the-net sweep (issue 12): a library for CTest's sample and the
# full grid's tool.
add_library(swish_through_grid STATIC through/through_grid.cpp)
target_link_libraries(swish_through_grid PUBLIC swish_engine PRIVATE swish_scene swish_flags)
add_executable(swish_through through/main.cpp)
target_link_libraries(swish_through PRIVATE swish_through_grid swish_flags)
target_compile_definitions(swish_through PRIVATE SWISH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(swish_through PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
