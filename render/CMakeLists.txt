# The renderer: view (State -> DrawList), GL context (OSMesa, EGL), renderer,
# mesh and texture import. One file each includes EGL and assimp; OSMesa is
# loaded at run time (dlopen), so the build needs no OSMesa headers.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
find_package(assimp CONFIG REQUIRED)
find_package(Freetype REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)

# The GLSL files, embedded at build time: an edited shader rebuilds, and the
# binary needs no shader files beside it.
set(SWISH_SHADERS
  shaders/lighting.glsl shaders/dither.glsl
  shaders/mesh.vert shaders/mesh.frag shaders/ground.frag
  shaders/impostor_size.glsl shaders/impostor.vert shaders/impostor.frag
  shaders/impostor_shadow.vert shaders/impostor_shadow.frag
  shaders/depth.vert shaders/depth.frag
  shaders/sky.vert shaders/sky.frag)
list(TRANSFORM SWISH_SHADERS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE SWISH_SHADER_PATHS)
set(SWISH_SHADER_CPP ${CMAKE_CURRENT_BINARY_DIR}/shader_files.cpp)
add_custom_command(OUTPUT ${SWISH_SHADER_CPP}
  COMMAND ${CMAKE_COMMAND} "-DFILES=${SWISH_SHADER_PATHS}" -DOUTPUT=${SWISH_SHADER_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/shaders/embed.cmake
  DEPENDS ${SWISH_SHADER_PATHS} ${CMAKE_CURRENT_SOURCE_DIR}/shaders/embed.cmake
  COMMENT "Embedding the GLSL shaders"
  VERBATIM)

add_library(swish_render STATIC
  view.cpp
  gl_context.cpp
  osmesa_context.cpp
  egl_context.cpp
  gl_api.cpp
  gl_objects.cpp
  shader_program.cpp
  ${SWISH_SHADER_CPP}
  camera.cpp
  impostors.cpp
  shadow_rects.cpp
  mesh_lod.cpp
  gpu_resources.cpp
  renderer.cpp
  asset_import.cpp
  scene_assets.cpp
  image_compare.cpp
  caption.cpp)
target_include_directories(swish_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swish_render PUBLIC swish_engine swish_scene swish_io
  PRIVATE PkgConfig::EGL assimp::assimp meshoptimizer::meshoptimizer Freetype::Freetype Threads::Threads ${CMAKE_DL_LIBS} swish_flags)
