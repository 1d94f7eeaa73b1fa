# The renderer: view (State -> DrawList), GL context (OSMesa, EGL), renderer,
# mesh and image I/O. One file each includes OSMesa, EGL and assimp.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
find_package(assimp CONFIG REQUIRED)
find_package(PNG REQUIRED)

add_library(swish_render STATIC
  view.cpp
  gl_context.cpp
  osmesa_context.cpp
  egl_context.cpp
  gl_api.cpp
  renderer.cpp
  asset_import.cpp
  png_io.cpp
  scene_assets.cpp
  frame_writer.cpp
  video.cpp
  process.cpp
  text_io.cpp
  frame_loop.cpp
  image_compare.cpp)
target_include_directories(swish_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swish_render PUBLIC swish_engine swish_scene
  PRIVATE PkgConfig::OSMESA PkgConfig::EGL assimp::assimp PNG::PNG PkgConfig::DEFLATE Threads::Threads swish_flags)
