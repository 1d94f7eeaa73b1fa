#pragma once
// GLSL programs built from named parts, so that a driver's complaint names
// the file and line it is about (render/shaders/mesh.frag:12:5: ...), not
// the position in one glued string.

#include <string>
#include <string_view>
#include <vector>

#include "render/gl_objects.hpp"
#include "render/shader_files.hpp"

namespace swish::render {

using ShaderParts = std::vector<ShaderFile>;

// The source handed to the driver: "#version 330 core", then each part in
// turn, each ending in a newline. (GLSL's "#line L K" would name the part,
// but Mesa reports every position as source 0 whatever K says; so the
// joined string's lines are mapped back to the parts instead.)
std::string joined_source(const ShaderParts& parts);

// A driver's log with each "S:LINE(COL)" (Mesa's form) or "S(LINE)" (the
// other drivers') at the start of a line, LINE counted in joined_source's
// string, put as "render/shaders/NAME:LINE:COL" with the part's own line.
// Anything it does not recognise stays as it is.
std::string named_log(std::string_view log, const ShaderParts& parts);

// Compiles and links a vertex and a fragment stage; throws GlError with the
// named log and the stage's files when either fails.
GlObject build_program(const Gl& gl, const ShaderParts& vertex, const ShaderParts& fragment);

// The same from the embedded files of these names.
GlObject build_program(const Gl& gl, const std::vector<std::string_view>& vertex,
                       const std::vector<std::string_view>& fragment);

// A program of the renderer: the files of each stage, joined in order.
struct ProgramFiles {
  std::vector<std::string_view> vertex, fragment;
};
// The renderer's programs (one table, which the renderer builds from and the
// tests build each of).
struct RendererPrograms {
  ProgramFiles mesh{{"mesh.vert"}, {"lighting.glsl", "mesh.frag"}};
  ProgramFiles impostor{{"impostor_size.glsl", "impostor.vert"}, {"lighting.glsl", "dither.glsl", "impostor.frag"}};
  ProgramFiles ground{{"mesh.vert"}, {"lighting.glsl", "ground.frag"}};
  ProgramFiles depth{{"depth.vert"}, {"depth.frag"}};
  ProgramFiles impostor_depth{{"impostor_size.glsl", "impostor_shadow.vert"}, {"dither.glsl", "impostor_shadow.frag"}};
  ProgramFiles sky{{"sky.vert"}, {"sky.frag"}};
  std::vector<ProgramFiles> all() const { return {mesh, impostor, ground, depth, impostor_depth, sky}; }
};

}  // namespace swish::render
