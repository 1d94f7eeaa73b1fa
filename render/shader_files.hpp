#pragma once
// The GLSL files of render/shaders/, embedded in the binary at build time
// (render/shaders/embed.cmake writes their table).

#include <string_view>
#include <vector>

namespace swish::render {

struct ShaderFile {
  std::string_view name;  // e.g. "mesh.frag"; error messages show render/shaders/NAME
  std::string_view text;
};

// Every embedded file, in the build's order.
const std::vector<ShaderFile>& shader_files();

// The embedded file of that name; throws std::out_of_range naming it.
const ShaderFile& shader_file(std::string_view name);

}  // namespace swish::render
