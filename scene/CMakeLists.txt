# The scene loader: the only code that knows TOML.
add_library(swish_scene STATIC scene_loader.cpp net_reader.cpp net_mesh_file.cpp obstacle_reader.cpp camera_fit.cpp scene_keys.cpp starter.cpp table_reader.cpp overrides.cpp toml_guard.cpp nearest.cpp data_dir.cpp)
target_include_directories(swish_scene PUBLIC ${PROJECT_SOURCE_DIR})
find_package(assimp CONFIG REQUIRED)
target_link_libraries(swish_scene PUBLIC swish_engine PRIVATE swish_io tomlplusplus::tomlplusplus assimp::assimp swish_flags)
# Where the binary looks for its data (scene/data_dir.hpp): the install's
# share/swish relative to its bin folder, then the source tree.
file(RELATIVE_PATH SWISH_DATA_FROM_BIN /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_DATADIR}/swish)
target_compile_definitions(swish_scene PRIVATE SWISH_BUILD_DATA_DIR="${PROJECT_SOURCE_DIR}"
                                               SWISH_DATA_FROM_BIN="${SWISH_DATA_FROM_BIN}")
