# The scene loader: the only code that knows TOML.
add_library(swish_scene STATIC scene_loader.cpp table_reader.cpp overrides.cpp toml_guard.cpp nearest.cpp)
target_include_directories(swish_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swish_scene PUBLIC swish_engine PRIVATE tomlplusplus::tomlplusplus swish_flags)
target_compile_definitions(swish_scene PRIVATE SWISH_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
