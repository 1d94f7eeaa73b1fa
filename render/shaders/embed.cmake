# Writes OUTPUT, a C++ file holding every GLSL file in FILES as a string with
# its name, so the binary needs no shader files at run time and a driver's
# error can name the file and line. Run at build time (cmake -P), so an edit
# to a shader rebuilds.
set(body "")
foreach(path IN LISTS FILES)
  get_filename_component(name "${path}" NAME)
  file(READ "${path}" text)
  string(FIND "${text}" ")swish_glsl\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${path} contains the raw string's delimiter")
  endif()
  string(APPEND body "    {\"${name}\", R\"swish_glsl(${text})swish_glsl\"},\n")
endforeach()
file(WRITE "${OUTPUT}.tmp"
  "// Generated from render/shaders/*.{glsl,vert,frag} by embed.cmake; do not edit.\n"
  "#include \"render/shader_files.hpp\"\n\n"
  "namespace swish::render {\n\n"
  "const std::vector<ShaderFile>& shader_files() {\n"
  "  static const std::vector<ShaderFile> files{\n${body}  };\n"
  "  return files;\n}\n\n}  // namespace swish::render\n")
# Only a changed text touches the output, so an unchanged build stays built.
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
