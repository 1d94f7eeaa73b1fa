cmake_minimum_required(VERSION 3.20)
project(swish VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SWISH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SWISH_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# Sanitizers for every swish target: "address,undefined" or "thread".
set(SWISH_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined or thread")
# libFuzzer harnesses (tests/fuzz/); needs clang.
option(SWISH_FUZZ "Build the libFuzzer harnesses (clang)" OFF)
# The command-line sources in two unity groups (tools/CMakeLists.txt); OFF
# gives a compile command per file (the lint stage's clang-tidy and IWYU).
option(SWISH_UNITY_CLI "Build the command-line sources in two unity groups" ON)
# Precompiled headers (cmake/SwishPch.cmake): Eigen and the standard
# library parsed once per build instead of once per file. OFF for the lint
# stage's compile commands, so that clang-tidy and IWYU see each file's own
# includes.
option(SWISH_PCH "Precompile the headers nearly every file includes" ON)

# Warnings and flags for every swish target, in one place.
# -ffp-contract=off keeps floating-point results identical whatever the
# compiler decides about fused multiply-adds: determinism is a feature.
# compile_commands.json, for clang-tidy (.ci/run lint).
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

add_library(swish_flags INTERFACE)
target_compile_options(swish_flags INTERFACE
  -Wall -Wextra -Wpedantic -Werror=switch -Wmissing-declarations -Wshadow -Wconversion -Wno-sign-conversion
  -ffp-contract=off -fno-math-errno
  $<$<CONFIG:Release>:-O2>)

if(SWISH_SANITIZE)
  # Every finding stops the program (no recovery), so a test that trips one fails.
  # Line tables at least, for the stack traces (a build type with debug
  # information keeps its own).
  target_compile_options(swish_flags INTERFACE -fsanitize=${SWISH_SANITIZE} -fno-sanitize-recover=all
                         -fno-omit-frame-pointer $<$<NOT:$<CONFIG:Debug,RelWithDebInfo>>:-g1>)
  target_link_options(swish_flags INTERFACE -fsanitize=${SWISH_SANITIZE})
endif()
if(SWISH_FUZZ)
  # Coverage for the fuzzer in the code it reaches (the loader and the engine).
  target_compile_options(swish_flags INTERFACE -fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# bin/, share/swish/, share/doc/swish/ under the prefix (scene/data_dir.hpp
# finds share/swish relative to the binary).
include(GNUInstallDirs)

add_subdirectory(engine)
add_subdirectory(scene)
add_subdirectory(io)
add_subdirectory(render)
add_subdirectory(tools)

# cmake --install BUILD [--prefix P]: the binary, its data (the default
# assets and the example scenes), the README and the LICENSE.
install(TARGETS swish RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/swish/assets)
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/swish/scenes FILES_MATCHING PATTERN "*.toml")
install(FILES README.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})

# find_package(swish) for a user's project: the installed command as
# swish::swish and swish_add_snapshot_test() (cmake/SwishSnapshot.cmake),
# relocatable with the prefix.
include(CMakePackageConfigHelpers)
set(SWISH_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/swish)
configure_package_config_file(cmake/swishConfig.cmake.in ${CMAKE_BINARY_DIR}/swishConfig.cmake
                              INSTALL_DESTINATION ${SWISH_CMAKE_DIR} PATH_VARS CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/swishConfigVersion.cmake COMPATIBILITY SameMinorVersion
                                 ARCH_INDEPENDENT)
install(FILES ${CMAKE_BINARY_DIR}/swishConfig.cmake ${CMAKE_BINARY_DIR}/swishConfigVersion.cmake
              cmake/SwishSnapshot.cmake DESTINATION ${SWISH_CMAKE_DIR})
# The project's own snapshot tests use the same function.
add_executable(swish::swish ALIAS swish)
include(cmake/SwishSnapshot.cmake)

if(SWISH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
include(cmake/SwishPch.cmake)

# cpack -G DEB (in BUILD): a Debian package of the install above under /usr;
# its dependencies are the shared libraries the binary links (dpkg-shlibdeps)
# and the programs swish runs: ffmpeg (--video), GNU parallel (compare),
# gnuplot (accuracy's plots). OpenGL: Mesa's EGL and its llvmpipe driver are
# needed (--gl egl, and auto's fallback); OSMesa, loaded at run time, is
# recommended (auto's first choice, gone from Mesa 25.1 on).
set(CPACK_PACKAGE_NAME swish)
set(CPACK_PACKAGE_VENDOR "the swish developers")
set(CPACK_PACKAGE_CONTACT "the swish developers <swish@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "off-screen animations of balls thrown into mass-spring nets")
set(CPACK_PACKAGE_DESCRIPTION
    "swish simulates a mass-spring net (a basket, a goal net, a hammock, a cloth) catching balls, under six integrators, and renders it headless with OpenGL (OSMesa or EGL) to PNG frames and videos.")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "ffmpeg, parallel, gnuplot-nox | gnuplot, libegl-mesa0, libgl1-mesa-dri, fonts-dejavu-core")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libosmesa6")
include(CPack)
