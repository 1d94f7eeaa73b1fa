# The renderer: view (State -> DrawList), GL context (OSMesa, EGL), renderer,
# mesh and texture import. One file each includes OSMesa, EGL and assimp.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
find_package(assimp CONFIG REQUIRED)

add_library(swish_render STATIC
  view.cpp
  gl_context.cpp
  osmesa_context.cpp
  egl_context.cpp
  gl_api.cpp
  renderer.cpp
  asset_import.cpp
  scene_assets.cpp
  image_compare.cpp)
target_include_directories(swish_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swish_render PUBLIC swish_engine swish_scene swish_io
  PRIVATE PkgConfig::OSMESA PkgConfig::EGL assimp::assimp Threads::Threads swish_flags)
