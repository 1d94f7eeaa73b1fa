# A project of its own that keeps snapshot tests of its scene with the
# installed swish:
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/swish/is/installed
#   ctest --test-dir build                               # check
#   SWISH_UPDATE_SNAPSHOTS=1 ctest --test-dir build      # accept what it draws now
cmake_minimum_required(VERSION 3.20)
project(trampoline_snapshots LANGUAGES NONE)
enable_testing()

find_package(swish 0.1 REQUIRED)

# The net at rest and the ball falling: pixels, the default metric.
swish_add_snapshot_test(NAME trampoline.falling SCENE scenes/trampoline.toml BASELINE snapshots/falling
                        FRAMES 0 10 SIZE 320x180)
# The ball in the net: SSIM, and frames within 1 mm of the baseline's state
# pass when the baseline's state drawn now matches.
swish_add_snapshot_test(NAME trampoline.caught SCENE scenes/trampoline.toml BASELINE snapshots/caught
                        FRAMES 24 40:42 SIZE 240x135 METRIC ssim PHYSICS_TOLERANCE 0.001)
