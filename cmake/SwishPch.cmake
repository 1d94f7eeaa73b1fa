# Precompiled headers (SWISH_PCH): the headers nearly every file includes,
# parsed once per build. swish_engine precompiles the common set and every
# other library and program reuses it; the test programs reuse one that
# adds GoogleTest. A file still includes what it uses (the lint stage
# builds without them and checks that).

set(SWISH_PCH_HEADERS <Eigen/Core> <Eigen/Geometry> <algorithm> <array> <cmath> <cstdint> <memory> <string> <vector>)

# Every C++ library and program defined in the given folders reuses a
# set: the GoogleTest programs the tests' (GoogleTest's compile definitions
# must match the set's, or the compiler ignores it), the rest the engine's.
function(swish_reuse_pch)
  foreach(dir IN LISTS ARGN)
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(t IN LISTS targets)
      get_target_property(type ${t} TYPE)
      get_target_property(libs ${t} LINK_LIBRARIES)
      if(t STREQUAL "swish_engine" OR t STREQUAL "swish_test_models" OR NOT type MATCHES "^(STATIC_LIBRARY|EXECUTABLE)$")
        continue()
      elseif(TARGET swish_test_models AND "GTest::gtest" IN_LIST libs)
        target_precompile_headers(${t} REUSE_FROM swish_test_models)
      else()
        target_precompile_headers(${t} REUSE_FROM swish_engine)
      endif()
    endforeach()
  endforeach()
endfunction()

if(SWISH_PCH)
  # GCC 12 warns of std::string copies past their bounds where they are not
  # (-Warray-bounds and -Wstringop-overflow on basic_string's inline
  # memcpy, GCC bug 105329); with <string> precompiled first it says so in
  # a few dozen places of the test programs, none of them real (the build
  # without PCH has none).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(swish_flags INTERFACE -Wno-array-bounds -Wno-stringop-overflow)
  endif()
  target_precompile_headers(swish_engine PRIVATE ${SWISH_PCH_HEADERS})
  if(TARGET swish_test_models)
    target_precompile_headers(swish_test_models PRIVATE ${SWISH_PCH_HEADERS} <gtest/gtest.h>)
    target_link_libraries(swish_test_models PRIVATE GTest::gtest)
  endif()
  swish_reuse_pch(${PROJECT_SOURCE_DIR}/engine ${PROJECT_SOURCE_DIR}/scene ${PROJECT_SOURCE_DIR}/io
                  ${PROJECT_SOURCE_DIR}/render ${PROJECT_SOURCE_DIR}/tools ${PROJECT_SOURCE_DIR}/tests)
endif()
