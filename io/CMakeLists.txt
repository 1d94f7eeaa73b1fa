# Files written whole, PNG encoding, child processes and the ffmpeg runner:
# the standard library, libpng and libdeflate only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
find_package(PNG REQUIRED)
add_library(swish_io STATIC text_io.cpp png_io.cpp frame_files.cpp frame_writer.cpp process.cpp ffmpeg.cpp video_format.cpp video_encoder.cpp)
target_include_directories(swish_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swish_io PRIVATE PNG::PNG PkgConfig::DEFLATE Threads::Threads swish_flags)
