#include "render/shader_program.hpp"

#include <cctype>
#include <stdexcept>

namespace swish::render {

const ShaderFile& shader_file(std::string_view name) {
  for (const ShaderFile& f : shader_files())
    if (f.name == name) return f;
  throw std::out_of_range("no embedded shader named " + std::string(name));
}

std::string joined_source(const ShaderParts& parts) {
  std::string s = "#version 330 core\n";
  for (const ShaderFile& part : parts) {
    s += part.text;
    if (s.back() != '\n') s += '\n';
  }
  return s;
}

namespace {

// Reads digits at `at`; false when there are none.
bool read_number(std::string_view s, std::size_t& at, std::size_t& value) {
  const std::size_t start = at;
  value = 0;
  while (at < s.size() && std::isdigit(static_cast<unsigned char>(s[at]))) value = value * 10 + (s[at++] - '0');
  return at > start;
}

std::size_t lines_in(std::string_view text) {
  std::size_t n = 0;
  for (char c : text) n += c == '\n';
  return n + (!text.empty() && text.back() != '\n');
}

// "render/shaders/NAME:L" for a line of the joined source (1: the version
// line), or "" when it is no part's.
std::string part_line(std::size_t row, const ShaderParts& parts) {
  std::size_t first = 2;  // the first part's first line
  for (const ShaderFile& part : parts) {
    const std::size_t n = lines_in(part.text);
    if (row >= first && row < first + n)
      return "render/shaders/" + std::string(part.name) + ":" + std::to_string(row - first + 1);
    first += n;
  }
  return "";
}

// One line of a log with its leading position named, or as it was.
std::string named_line(std::string_view line, const ShaderParts& parts) {
  std::size_t at = 0, source = 0, row = 0, col = 0;
  if (!read_number(line, at, source) || at >= line.size()) return std::string(line);
  std::string column;
  if (line[at] == ':') {  // Mesa: 0:12(5):
    ++at;
    if (!read_number(line, at, row) || at >= line.size() || line[at] != '(') return std::string(line);
    ++at;
    if (!read_number(line, at, col) || at >= line.size() || line[at] != ')') return std::string(line);
    column = ":" + std::to_string(col);
  } else if (line[at] == '(') {  // 0(12) :
    ++at;
    if (!read_number(line, at, row) || at >= line.size() || line[at] != ')') return std::string(line);
  } else {
    return std::string(line);
  }
  ++at;
  const std::string where = part_line(row, parts);
  return where.empty() ? std::string(line) : where + column + std::string(line.substr(at));
}

std::string names_of(const ShaderParts& parts) {
  std::string s;
  for (const ShaderFile& f : parts) s += (s.empty() ? "" : " + ") + std::string(f.name);
  return s;
}

GlObject compile(const Gl& gl, GLenum stage, const ShaderParts& parts) {
  GlObject s = GlObject::shader(gl, stage);
  const std::string text = joined_source(parts);
  const char* src = text.c_str();
  gl.ShaderSource(s.id(), 1, &src, nullptr);
  gl.CompileShader(s.id());
  GLint ok = 0;
  gl.GetShaderiv(s.id(), GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    gl.GetShaderInfoLog(s.id(), sizeof log, nullptr, log);
    throw GlError("shader compilation failed (" + names_of(parts) + "):\n" + named_log(log, parts));
  }
  return s;
}

ShaderParts embedded(const std::vector<std::string_view>& names) {
  ShaderParts parts;
  for (std::string_view n : names) parts.push_back(shader_file(n));
  return parts;
}

}  // namespace

std::string named_log(std::string_view log, const ShaderParts& parts) {
  std::string out;
  while (!log.empty()) {
    const std::size_t end = log.find('\n');
    out += named_line(log.substr(0, end), parts);
    if (end == std::string_view::npos) break;
    out += '\n';
    log.remove_prefix(end + 1);
  }
  return out;
}

GlObject build_program(const Gl& gl, const ShaderParts& vertex, const ShaderParts& fragment) {
  const GlObject v = compile(gl, GL_VERTEX_SHADER, vertex), f = compile(gl, GL_FRAGMENT_SHADER, fragment);
  GlObject p(gl, GlKind::kProgram);
  gl.AttachShader(p.id(), v.id());
  gl.AttachShader(p.id(), f.id());
  gl.LinkProgram(p.id());
  GLint ok = 0;
  gl.GetProgramiv(p.id(), GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    gl.GetProgramInfoLog(p.id(), sizeof log, nullptr, log);
    throw GlError("shader linking failed (" + names_of(vertex) + ", " + names_of(fragment) + "):\n" +
                  named_log(log, fragment));
  }
  return p;
}

GlObject build_program(const Gl& gl, const std::vector<std::string_view>& vertex,
                       const std::vector<std::string_view>& fragment) {
  return build_program(gl, embedded(vertex), embedded(fragment));
}

}  // namespace swish::render
