# swish_add_snapshot_test: a CTest that renders frames of a scene and
# compares them with a baseline folder through `swish snapshot`.
#
#   swish_add_snapshot_test(NAME name SCENE scene.toml BASELINE folder
#                           FRAMES 0 15 40:45
#                           [SIZE 320x180] [FPS 30] [TOLERANCE 0.02]
#                           [MAX_FRACTION 0.0005] [METRIC pixels|ssim]
#                           [MIN_SSIM 0.99] [PHYSICS_TOLERANCE metres]
#                           [KEEP_ACTUAL] [SET key=value ...])
#
# SCENE and BASELINE are taken from the current source folder when
# relative. The test writes NAME.junit.xml (JUnit, one testcase per frame)
# and, when a frame fails, its report NAME.report/ (captioned expected |
# actual | difference images and summary.txt) in the current binary folder.
# SIZE and FPS, when left out, are the baseline's (320x180 and 30 for a new
# one). Running the tests with SWISH_UPDATE_SNAPSHOTS=1 in the environment
# rewrites the baselines instead (`SWISH_UPDATE_SNAPSHOTS=1 ctest -R NAME`);
# SWISH_UPDATE_SNAPSHOTS=alternative adds each frame that matches none of a
# baseline's images as an alternative. KEEP_ACTUAL writes every frame drawn
# into NAME.report/actual/ (for a CI job to upload, to accept one as an
# alternative frame_NNNNN_1.png by hand).
# The command run is the target swish::swish (find_package(swish) makes it).
function(swish_add_snapshot_test)
  cmake_parse_arguments(PARSE_ARGV 0 S "KEEP_ACTUAL"
                        "NAME;SCENE;BASELINE;SIZE;FPS;TOLERANCE;MAX_FRACTION;METRIC;MIN_SSIM;PHYSICS_TOLERANCE"
                        "FRAMES;SET")
  foreach(required NAME SCENE BASELINE FRAMES)
    if("${S_${required}}" STREQUAL "")
      message(FATAL_ERROR "swish_add_snapshot_test: ${required} is required")
    endif()
  endforeach()
  if(S_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "swish_add_snapshot_test(${S_NAME}): unknown arguments ${S_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT TARGET swish::swish)
    message(FATAL_ERROR "swish_add_snapshot_test: no target swish::swish (find_package(swish) first)")
  endif()
  get_filename_component(scene "${S_SCENE}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  get_filename_component(baseline "${S_BASELINE}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT EXISTS "${scene}")
    message(FATAL_ERROR "swish_add_snapshot_test(${S_NAME}): SCENE ${scene} does not exist")
  endif()
  list(JOIN S_FRAMES "," frames)
  set(args snapshot "${scene}" --baseline "${baseline}" --frames "${frames}"
           --report "${CMAKE_CURRENT_BINARY_DIR}/${S_NAME}.report"
           --junit "${CMAKE_CURRENT_BINARY_DIR}/${S_NAME}.junit.xml")
  foreach(pair SIZE:--size FPS:--fps TOLERANCE:--tolerance MAX_FRACTION:--max-fraction METRIC:--metric
               MIN_SSIM:--min-ssim PHYSICS_TOLERANCE:--physics-tolerance)
    string(REPLACE ":" ";" pair "${pair}")
    list(GET pair 0 key)
    list(GET pair 1 option)
    if(DEFINED S_${key})
      list(APPEND args ${option} "${S_${key}}")
    endif()
  endforeach()
  if(S_KEEP_ACTUAL)
    list(APPEND args --keep-actual)
  endif()
  foreach(s IN LISTS S_SET)
    list(APPEND args --set "${s}")
  endforeach()
  add_test(NAME ${S_NAME} COMMAND $<TARGET_FILE:swish::swish> ${args})
  set_property(TEST ${S_NAME} APPEND PROPERTY LABELS snapshot)
endfunction()
