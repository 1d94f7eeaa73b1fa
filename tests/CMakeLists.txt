include(GoogleTest)

# Tests mirror the sources: tests/engine/X_test.cpp tests engine/X.cpp.
add_executable(swish_engine_tests
  engine/test_models.cpp
  engine/integrators_test.cpp
  engine/collisions_test.cpp
  engine/net_builder_test.cpp
  engine/stability_test.cpp
  engine/simulation_test.cpp
  engine/scene/scene_loader_test.cpp)
target_include_directories(swish_engine_tests PRIVATE engine)
target_link_libraries(swish_engine_tests PRIVATE swish_engine swish_scene GTest::gtest GTest::gtest_main swish_flags)
target_compile_definitions(swish_engine_tests PRIVATE SWISH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(swish_engine_tests DISCOVERY_TIMEOUT 60)

add_executable(swish_render_tests render/renderer_test.cpp render/view_test.cpp)
target_link_libraries(swish_render_tests PRIVATE swish_render GTest::gtest GTest::gtest_main swish_flags)
target_compile_definitions(swish_render_tests PRIVATE SWISH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(swish_render_tests DISCOVERY_TIMEOUT 60)

# The command line: exit codes, messages, nothing written on bad input.
add_test(NAME cli.swish COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/swish_cli_test.sh
         $<TARGET_FILE:swish> ${PROJECT_SOURCE_DIR})
