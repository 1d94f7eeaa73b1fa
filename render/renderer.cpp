#include "render/renderer.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "render/gl_api.hpp"

namespace swish::render {

namespace {

using Mat4 = Eigen::Matrix4f;
using Vec3 = Eigen::Vector3f;

// Lighting shared by every lit surface: a sun with a 3 x 3 PCF shadow lookup,
// a sky fill from above, a faint ground bounce, a specular highlight, and
// distance fog towards the horizon colour. Textures are sRGB; light is
// computed linearly and tone-mapped back.
const char* kLighting = R"(
uniform vec3 u_light_dir;
uniform vec3 u_eye;
uniform vec3 u_horizon_linear;
uniform sampler2DShadow u_shadow;
uniform int u_unshadowed;  // 1: the sun is seen everywhere, 2: nowhere (the cached backgrounds)
float sun_visibility(vec4 lp, float ndl) {
  if (u_unshadowed == 1) return 1.0;
  if (u_unshadowed == 2) return 0.0;
  vec3 p = lp.xyz / lp.w * 0.5 + 0.5;
  if (p.z > 1.0 || p.x < 0.0 || p.x > 1.0 || p.y < 0.0 || p.y > 1.0) return 1.0;
  float bias = 0.0008 + 0.0025 * (1.0 - ndl);
  // Four bilinear compares at half-texel offsets: a 3 x 3 texel footprint
  // for 16 depth fetches instead of 36.
  vec2 t = 0.5 / vec2(textureSize(u_shadow, 0));
  float s = texture(u_shadow, vec3(p.xy + vec2(-t.x, -t.y), p.z - bias)) +
            texture(u_shadow, vec3(p.xy + vec2(t.x, -t.y), p.z - bias)) +
            texture(u_shadow, vec3(p.xy + vec2(-t.x, t.y), p.z - bias)) +
            texture(u_shadow, vec3(p.xy + vec2(t.x, t.y), p.z - bias));
  return 0.25 * s;
}
// The light a surface sends back, before tone mapping, and its fog.
vec4 radiance_fog(vec3 albedo, vec3 n, vec3 world, vec4 lp, float shininess) {
  vec3 l = normalize(u_light_dir);
  float ndl = max(dot(n, l), 0.0);
  float vis = sun_visibility(lp, ndl);
  vec3 sun = vec3(1.0, 0.95, 0.88) * 2.4 * ndl * vis;
  vec3 fill = vec3(0.50, 0.62, 0.85) * 0.55 * (0.6 + 0.4 * n.y);
  vec3 bounce = vec3(0.30, 0.34, 0.24) * 0.25 * (0.5 - 0.5 * n.y);
  vec3 v = normalize(u_eye - world);
  vec3 h = normalize(l + v);
  float spec = shininess > 0.0 ? pow(max(dot(n, h), 0.0), shininess) * 0.35 * vis * step(0.0, dot(n, l)) : 0.0;
  vec3 c = albedo * (sun + fill + bounce) + vec3(spec);
  float fog = 1.0 - exp(-max(length(u_eye - world) - 25.0, 0.0) / 70.0);
  return vec4(c, fog);
}
// Tone map, fog, and the display encoding.
vec3 encode(vec4 c) {
  vec3 t = c.rgb / (c.rgb + vec3(0.85));  // Reinhard-style tone map
  t = mix(t, u_horizon_linear, c.a);
  // Encoded here, not by an sRGB framebuffer: llvmpipe's sRGB store path made
  // frames 30% slower (measured).
  return pow(t, vec3(1.0 / 2.2));
}
vec3 shade(vec3 albedo, vec3 n, vec3 world, vec4 lp, float shininess) {
  return encode(radiance_fog(albedo, n, world, lp, shininess));
}
)";

const char* kMeshVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
uniform mat4 u_model, u_normal_matrix, u_view_proj, u_light_view_proj;
uniform float u_uv_scale;
out vec3 v_world; out vec3 v_normal; out vec2 v_uv; out vec4 v_light;
void main() {
  vec4 w = u_model * vec4(a_pos, 1.0);
  v_world = w.xyz;
  v_normal = mat3(u_normal_matrix) * a_normal;
  v_uv = a_uv * u_uv_scale;
  v_light = u_light_view_proj * w;
  gl_Position = u_view_proj * w;
}
)";

const char* kMeshFs = R"(
in vec3 v_world; in vec3 v_normal; in vec2 v_uv; in vec4 v_light;
uniform sampler2D u_texture;
uniform int u_textured;
uniform vec3 u_tint_linear;
uniform float u_shininess;
uniform int u_linear_out;
out vec4 color;
void main() {
  // sRGB textures: the sampler returns linear values.
  vec3 albedo = u_tint_linear;
  if (u_textured != 0) albedo *= texture(u_texture, v_uv).rgb;
  vec4 rf = radiance_fog(albedo, normalize(v_normal), v_world, v_light, u_shininess);
  // 1: the light itself, for the ground's caches (float textures).
  color = u_linear_out != 0 ? rf : vec4(encode(rf), 1.0);
}
)";

// The shadowed ground, cheaply: the light the ground sends back in full sun
// and in full shadow is cached per camera (with its fog); a pixel mixes the
// two by how much of the sun it sees, which is exactly how the sun's term
// enters, then tone-maps and encodes as every surface does.
const char* kGroundFs = R"(
in vec3 v_world; in vec3 v_normal; in vec2 v_uv; in vec4 v_light;
uniform sampler2D u_lit, u_dark;
out vec4 color;
void main() {
  float vis = sun_visibility(v_light, max(dot(normalize(v_normal), normalize(u_light_dir)), 0.0));
  ivec2 at = ivec2(gl_FragCoord.xy);
  vec4 lit = texelFetch(u_lit, at, 0), dark = texelFetch(u_dark, at, 0);
  if (lit.a < 0.0) discard;  // no ground at this pixel's centre: the background's edge stands
  color = vec4(encode(vec4(dark.rgb + vis * (lit.rgb - dark.rgb), lit.a)), 1.0);
}
)";

// Impostors: a quad per string or knot; the fragment rebuilds the normal of a
// tube (coord.y = 0) or a sphere from the quad's frame: n = e1 x + e2 y + e3 sqrt(1 - x^2 - y^2).
const char* kImpostorVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_e1;
layout(location = 2) in vec3 a_e2;
layout(location = 3) in vec3 a_e3;
layout(location = 4) in vec2 a_coord;
layout(location = 5) in vec3 a_color;
uniform mat4 u_view_proj, u_light_view_proj;
out vec3 v_world; out vec3 v_e1; out vec3 v_e2; out vec3 v_e3; out vec2 v_coord; out vec3 v_color; out vec4 v_light;
void main() {
  v_world = a_pos; v_e1 = a_e1; v_e2 = a_e2; v_e3 = a_e3; v_coord = a_coord; v_color = a_color;
  v_light = u_light_view_proj * vec4(a_pos, 1.0);
  gl_Position = u_view_proj * vec4(a_pos, 1.0);
}
)";

const char* kImpostorFs = R"(
in vec3 v_world; in vec3 v_e1; in vec3 v_e2; in vec3 v_e3; in vec2 v_coord; in vec3 v_color; in vec4 v_light;
out vec4 color;
void main() {
  float r2 = dot(v_coord, v_coord);
  if (r2 > 1.0) discard;
  vec3 n = normalize(v_e1 * v_coord.x + v_e2 * v_coord.y + v_e3 * sqrt(1.0 - r2));
  color = vec4(shade(v_color, n, v_world, v_light, 24.0), 1.0);
}
)";

const char* kDepthVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 4) in vec2 a_coord;
uniform mat4 u_model, u_light_view_proj;
out vec2 v_coord;
void main() { v_coord = a_coord; gl_Position = u_light_view_proj * u_model * vec4(a_pos, 1.0); }
)";

const char* kDepthFs = R"(#version 330 core
in vec2 v_coord;
void main() { if (dot(v_coord, v_coord) > 1.0) discard; }
)";

const char* kSkyVs = R"(#version 330 core
out vec2 v_ndc;
void main() {
  vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
  v_ndc = p;
  gl_Position = vec4(p, 1.0, 1.0);
}
)";

const char* kSkyFs = R"(#version 330 core
in vec2 v_ndc;
uniform mat4 u_inv_view_proj;
uniform vec3 u_top, u_horizon, u_light_dir;
out vec4 color;
void main() {
  vec4 far = u_inv_view_proj * vec4(v_ndc, 1.0, 1.0);
  vec4 near = u_inv_view_proj * vec4(v_ndc, -1.0, 1.0);
  vec3 dir = normalize(far.xyz / far.w - near.xyz / near.w);
  float t = clamp(dir.y, 0.0, 1.0);
  vec3 c = mix(u_horizon, u_top, pow(t, 0.6));
  float sun = pow(max(dot(dir, normalize(u_light_dir)), 0.0), 600.0);
  color = vec4(c + vec3(1.0, 0.95, 0.85) * sun, 1.0);
}
)";

Mat4 look_at(const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 f = (target - eye).normalized();
  Vec3 s = f.cross(up);
  if (s.squaredNorm() < 1e-12f) s = f.cross(Vec3(0, 0, 1));
  s.normalize();
  const Vec3 u = s.cross(f);
  Mat4 m = Mat4::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Mat4 perspective(float fov_deg, float aspect, float near, float far) {
  const float t = 1.0f / std::tan(fov_deg * 3.14159265f / 360.0f);
  Mat4 m = Mat4::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (far + near) / (near - far);
  m(2, 3) = 2.0f * far * near / (near - far);
  m(3, 2) = -1.0f;
  return m;
}

Mat4 ortho(float half, float near, float far) {
  Mat4 m = Mat4::Identity();
  m(0, 0) = m(1, 1) = 1.0f / half;
  m(2, 2) = -2.0f / (far - near);
  m(2, 3) = -(far + near) / (far - near);
  return m;
}

// sRGB colour -> linear (the shaders light in linear space).
Vec3 linear(const Vec3& c) { return c.array().pow(2.2f).matrix(); }

struct GpuMesh {
  GLuint vao = 0, vbo[4] = {};
  GLsizei count = 0;
};

// Per impostor vertex: pos, e1, e2, e3, coord, color.
constexpr int kImpostorFloats = 17;

}  // namespace

struct Renderer::Impl {
  Gl gl;
  RenderOptions opt;
  GLuint mesh_prog = 0, impostor_prog = 0, depth_prog = 0, sky_prog = 0, ground_prog = 0;
  // The ground in full sun and in full shadow, resolved, for ground_prog.
  GLuint lit_fbo = 0, lit_tex = 0, dark_fbo = 0, dark_tex = 0;
  GpuMesh ball, cylinder, ground;
  GLuint ball_tex = 0, ground_tex = 0;
  GLuint msaa_fbo = 0, msaa_color = 0, msaa_depth = 0, resolve_fbo = 0, resolve_color = 0;
  // The background (ground in full sun, and sky) as last drawn, multisampled
  // like the frame, and what it was drawn for.
  GLuint background_fbo = 0, background_color = 0, background_depth = 0;
  std::vector<float> background_key;
  GLuint shadow_fbo = 0, shadow_tex = 0;
  GLuint impostor_vao = 0, impostor_vbo = 0, empty_vao = 0;
  std::vector<float> impostors;

  Impl(const GlContext& ctx, const RenderAssets& assets, RenderOptions o) : gl(ctx), opt(o) {
    if (opt.width < 2 || opt.height < 2) throw std::invalid_argument("the image must be at least 2 x 2 pixels");
    const std::string header = "#version 330 core\n";
    mesh_prog = program(kMeshVs, (header + kLighting + kMeshFs).c_str());
    impostor_prog = program(kImpostorVs, (header + kLighting + kImpostorFs).c_str());
    ground_prog = program(kMeshVs, (header + kLighting + kGroundFs).c_str());
    depth_prog = program(kDepthVs, kDepthFs);
    sky_prog = program(kSkyVs, kSkyFs);
    ball = upload(assets.ball);
    cylinder = upload(assets.cylinder);
    ground = upload(ground_mesh());
    ball_tex = texture(assets.ball_texture);
    ground_tex = texture(assets.ground_texture);
    gl.GenVertexArrays(1, &empty_vao);
    gl.GenVertexArrays(1, &impostor_vao);
    gl.GenBuffers(1, &impostor_vbo);
    gl.BindVertexArray(impostor_vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, impostor_vbo);
    const int sizes[6] = {3, 3, 3, 3, 2, 3};
    int offset = 0;
    for (int a = 0; a < 6; ++a) {
      gl.EnableVertexAttribArray(static_cast<GLuint>(a));
      gl.VertexAttribPointer(static_cast<GLuint>(a), sizes[a], GL_FLOAT, GL_FALSE, kImpostorFloats * 4,
                             reinterpret_cast<void*>(static_cast<std::size_t>(offset) * 4));
      offset += sizes[a];
    }
    framebuffers();
  }

  ~Impl() {
    for (GLuint p : {mesh_prog, impostor_prog, depth_prog, sky_prog, ground_prog}) gl.DeleteProgram(p);
    GLuint cache_fbos[] = {lit_fbo, dark_fbo};
    gl.DeleteFramebuffers(2, cache_fbos);
    GLuint cache_tex[] = {lit_tex, dark_tex};
    gl.DeleteTextures(2, cache_tex);
    for (GpuMesh* m : {&ball, &cylinder, &ground}) {
      gl.DeleteVertexArrays(1, &m->vao);
      gl.DeleteBuffers(4, m->vbo);
    }
    GLuint tex[] = {ball_tex, ground_tex, shadow_tex};
    gl.DeleteTextures(3, tex);
    GLuint fbos[] = {msaa_fbo, resolve_fbo, shadow_fbo, background_fbo};
    gl.DeleteFramebuffers(4, fbos);
    GLuint rbs[] = {msaa_color, msaa_depth, resolve_color, background_color, background_depth};
    gl.DeleteRenderbuffers(5, rbs);
    gl.DeleteVertexArrays(1, &impostor_vao);
    gl.DeleteVertexArrays(1, &empty_vao);
    gl.DeleteBuffers(1, &impostor_vbo);
  }

  GLuint shader(GLenum kind, const char* src) {
    const GLuint s = gl.CreateShader(kind);
    gl.ShaderSource(s, 1, &src, nullptr);
    gl.CompileShader(s);
    GLint ok = 0;
    gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[4096];
      gl.GetShaderInfoLog(s, sizeof log, nullptr, log);
      throw GlError(std::string("shader compilation failed: ") + log);
    }
    return s;
  }

  GLuint program(const char* vs, const char* fs) {
    const GLuint p = gl.CreateProgram(), v = shader(GL_VERTEX_SHADER, vs), f = shader(GL_FRAGMENT_SHADER, fs);
    gl.AttachShader(p, v);
    gl.AttachShader(p, f);
    gl.LinkProgram(p);
    gl.DeleteShader(v);
    gl.DeleteShader(f);
    GLint ok = 0;
    gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[4096];
      gl.GetProgramInfoLog(p, sizeof log, nullptr, log);
      throw GlError(std::string("shader linking failed: ") + log);
    }
    return p;
  }

  static Mesh ground_mesh() {
    // A 400 m square; texture coordinates in metres (scaled by the tile size).
    Mesh m;
    const float e = 200.0f;
    m.position = {-e, 0, -e, e, 0, -e, e, 0, e, -e, 0, e};
    m.normal = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
    m.uv = {-e, -e, e, -e, e, e, -e, e};
    m.index = {0, 2, 1, 0, 3, 2};
    return m;
  }

  GpuMesh upload(const Mesh& mesh) {
    GpuMesh g;
    g.count = static_cast<GLsizei>(mesh.index.size());
    gl.GenVertexArrays(1, &g.vao);
    gl.BindVertexArray(g.vao);
    gl.GenBuffers(4, g.vbo);
    const std::vector<float>* attrs[3] = {&mesh.position, &mesh.normal, &mesh.uv};
    const int sizes[3] = {3, 3, 2};
    for (int a = 0; a < 3; ++a) {
      gl.BindBuffer(GL_ARRAY_BUFFER, g.vbo[a]);
      gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(attrs[a]->size() * 4), attrs[a]->data(), GL_STATIC_DRAW);
      gl.EnableVertexAttribArray(static_cast<GLuint>(a));
      gl.VertexAttribPointer(static_cast<GLuint>(a), sizes[a], GL_FLOAT, GL_FALSE, 0, nullptr);
    }
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.vbo[3]);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.index.size() * 4), mesh.index.data(),
                  GL_STATIC_DRAW);
    return g;
  }

  GLuint texture(const Image& img) {
    GLuint t = 0;
    gl.GenTextures(1, &t);
    gl.BindTexture(GL_TEXTURE_2D, t);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, img.width, img.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
    gl.GenerateMipmap(GL_TEXTURE_2D);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    return t;
  }

  // A colour and depth framebuffer of the frame's size and samples.
  void multisampled(GLuint& fbo, GLuint& color, GLuint& depth, int samples, const char* what) {
    const int w = opt.width, h = opt.height;
    gl.GenFramebuffers(1, &fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.GenRenderbuffers(1, &color);
    gl.BindRenderbuffer(GL_RENDERBUFFER, color);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    gl.GenRenderbuffers(1, &depth);
    gl.BindRenderbuffer(GL_RENDERBUFFER, depth);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, w, h);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw GlError(std::string("the ") + what + " framebuffer is incomplete (" + std::to_string(w) + " x " +
                    std::to_string(h) + ")");
  }

  // A float colour texture of the frame's size as a framebuffer.
  void single_sampled(GLuint& fbo, GLuint& tex, const char* what) {
    gl.GenTextures(1, &tex);
    gl.BindTexture(GL_TEXTURE_2D, tex);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, opt.width, opt.height, 0, GL_RGBA, GL_FLOAT, nullptr);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.GenFramebuffers(1, &fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw GlError(std::string("the ") + what + " framebuffer is incomplete");

  }

  void framebuffers() {
    // 0 asks for no multisampling; 1 would be rounded up (llvmpipe gives 4).
    const int w = opt.width, h = opt.height;
    const int samples = opt.samples <= 1 ? 0 : opt.samples;
    multisampled(msaa_fbo, msaa_color, msaa_depth, samples, "multisampled");
    multisampled(background_fbo, background_color, background_depth, samples, "background");
    single_sampled(lit_fbo, lit_tex, "sunlit ground");
    single_sampled(dark_fbo, dark_tex, "shadowed ground");

    gl.GenFramebuffers(1, &resolve_fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
    gl.GenRenderbuffers(1, &resolve_color);
    gl.BindRenderbuffer(GL_RENDERBUFFER, resolve_color);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_color);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw GlError("the resolve framebuffer is incomplete");
    gl.GenTextures(1, &shadow_tex);
    gl.BindTexture(GL_TEXTURE_2D, shadow_tex);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT16, opt.shadow_map, opt.shadow_map, 0, GL_DEPTH_COMPONENT,
                  GL_UNSIGNED_SHORT, nullptr);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    gl.GenFramebuffers(1, &shadow_fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_tex, 0);
    gl.DrawBuffer(GL_NONE);
    gl.ReadBuffer(GL_NONE);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw GlError("the shadow framebuffer is incomplete");
  }

  // Quads for the strings and knots, facing `toward` (a point: the eye; or,
  // for the shadow pass, far along the light).
  void build_impostors(const DrawList& list, const Vec3& eye, bool directional, const Vec3& light) {
    impostors.clear();
    auto vertex = [&](const Vec3& p, const Vec3& e1, const Vec3& e2, const Vec3& e3, float x, float y, const Vec3& c) {
      impostors.insert(impostors.end(), {p.x(), p.y(), p.z(), e1.x(), e1.y(), e1.z(), e2.x(), e2.y(), e2.z(), e3.x(),
                                         e3.y(), e3.z(), x, y, c.x(), c.y(), c.z()});
    };
    auto view_dir = [&](const Vec3& p) { return directional ? light : Vec3((eye - p).normalized()); };
    for (const Segment& s : list.segments) {
      const Vec3 axis = s.b - s.a;
      if (axis.squaredNorm() == 0.0f) continue;
      const Vec3 mid = 0.5f * (s.a + s.b);
      Vec3 side = axis.cross(view_dir(mid));
      if (side.squaredNorm() < 1e-12f) continue;
      side.normalize();
      const Vec3 toward = side.cross(axis.normalized());
      const Vec3 w = s.radius * side, zero = Vec3::Zero();
      // Two triangles: a-w, a+w, b+w / a-w, b+w, b-w.
      vertex(s.a - w, side, zero, toward, -1, 0, s.color);
      vertex(s.a + w, side, zero, toward, 1, 0, s.color);
      vertex(s.b + w, side, zero, toward, 1, 0, s.color);
      vertex(s.a - w, side, zero, toward, -1, 0, s.color);
      vertex(s.b + w, side, zero, toward, 1, 0, s.color);
      vertex(s.b - w, side, zero, toward, -1, 0, s.color);
    }
    for (const Knot& k : list.knots) {
      const Vec3 to = view_dir(k.center);
      Vec3 right = Vec3::UnitY().cross(to);
      if (right.squaredNorm() < 1e-12f) right = Vec3::UnitX();
      right.normalize();
      const Vec3 up = to.cross(right);
      const Vec3 r = k.radius * right, u = k.radius * up;
      vertex(k.center - r - u, right, up, to, -1, -1, k.color);
      vertex(k.center + r - u, right, up, to, 1, -1, k.color);
      vertex(k.center + r + u, right, up, to, 1, 1, k.color);
      vertex(k.center - r - u, right, up, to, -1, -1, k.color);
      vertex(k.center + r + u, right, up, to, 1, 1, k.color);
      vertex(k.center - r + u, right, up, to, -1, 1, k.color);
    }
    gl.BindBuffer(GL_ARRAY_BUFFER, impostor_vbo);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(impostors.size() * 4), impostors.data(), GL_STREAM_DRAW);
  }

  GLint loc(GLuint p, const char* name) { return gl.GetUniformLocation(p, name); }
  void set(GLuint p, const char* name, const Mat4& m) { gl.UniformMatrix4fv(loc(p, name), 1, GL_FALSE, m.data()); }
  void set(GLuint p, const char* name, const Vec3& v) { gl.Uniform3fv(loc(p, name), 1, v.data()); }

  void draw_meshes(const DrawList& list, GLuint prog, bool shadow_pass) {
    // The meshes are closed (a cylinder's ends sit inside its joints), so
    // their far sides need no shading: llvmpipe shades thin slivers (a
    // cylinder's sides, seen from afar) in whole 4 x 4 blocks, and culling
    // them took a sixth off a frame's drawing (measured).
    gl.Enable(GL_CULL_FACE);
    gl.CullFace(GL_BACK);
    for (const MeshInstance& mi : list.meshes) {
      const GpuMesh& g = mi.mesh == MeshKind::kBall ? ball : cylinder;
      set(prog, "u_model", mi.model);
      if (!shadow_pass) {
        Mat4 normal = Mat4::Identity();
        normal.block<3, 3>(0, 0) = mi.model.block<3, 3>(0, 0).inverse().transpose();
        set(prog, "u_normal_matrix", normal);
        set(prog, "u_tint_linear", linear(mi.tint));
        gl.Uniform1i(loc(prog, "u_textured"), mi.textured ? 1 : 0);
        gl.Uniform1f(loc(prog, "u_shininess"), mi.mesh == MeshKind::kBall ? 40.0f : 64.0f);
        gl.Uniform1f(loc(prog, "u_uv_scale"), 1.0f);
        gl.ActiveTexture(GL_TEXTURE0);
        gl.BindTexture(GL_TEXTURE_2D, ball_tex);
      }
      gl.BindVertexArray(g.vao);
      gl.DrawElementsInstanced(GL_TRIANGLES, g.count, GL_UNSIGNED_INT, nullptr, 1);
    }
    gl.Disable(GL_CULL_FACE);
  }

  // The sky at the far plane, where nothing else was drawn.
  void draw_sky(const DrawList& list, const Mat4& view_proj) {
    gl.DepthFunc(GL_LEQUAL);
    gl.DepthMask(GL_FALSE);
    gl.UseProgram(sky_prog);
    set(sky_prog, "u_inv_view_proj", Mat4(view_proj.inverse()));
    set(sky_prog, "u_top", list.sky_top);
    set(sky_prog, "u_horizon", list.sky_horizon);
    set(sky_prog, "u_light_dir", list.light_dir.normalized());
    gl.BindVertexArray(empty_vao);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.DepthMask(GL_TRUE);
    gl.DepthFunc(GL_LESS);
  }

  // Everything the background depends on.
  static std::vector<float> background_key_of(const DrawList& l) {
    const auto& c = l.camera;
    return {c.eye.x(),       c.eye.y(),       c.eye.z(),       c.target.x(),    c.target.y(),    c.target.z(),
            c.up.x(),        c.up.y(),        c.up.z(),        c.fov_deg,       l.light_dir.x(), l.light_dir.y(),
            l.light_dir.z(), l.sky_top.x(),   l.sky_top.y(),   l.sky_top.z(),   l.sky_horizon.x(),
            l.sky_horizon.y(), l.sky_horizon.z(), l.ground_y,  l.ground_tile_m};
  }

  // The screen rectangle (x, y, width, height in pixels) holding every point
  // of the ground that casters within the box can shade: the box's corners
  // and their shadows along the sun onto the ground, seen by the camera,
  // plus two pixels of margin. The whole screen when a shadow runs
  // off to the horizon or a point is behind the camera.
  std::array<int, 4> shadow_rect(const DrawList& list, const Vec3& box_min, const Vec3& box_max, const Vec3& light,
                                 const Mat4& view_proj) const {
    const std::array<int, 4> full{0, 0, opt.width, opt.height};
    if (light.y() < 0.05f) return full;
    float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner((k & 1) ? box_max.x() : box_min.x(), (k & 2) ? box_max.y() : box_min.y(),
                        (k & 4) ? box_max.z() : box_min.z());
      const float above = std::max(corner.y() - list.ground_y, 0.0f);
      const Vec3 on_ground(corner.x(), list.ground_y, corner.z());
      for (const Vec3& p : {on_ground, Vec3(on_ground - (above / light.y()) * Vec3(light.x(), 0.0f, light.z()))}) {
        const Eigen::Vector4f q = view_proj * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
        if (q.w() <= 1e-4f) return full;
        const float sx = (q.x() / q.w() * 0.5f + 0.5f) * static_cast<float>(opt.width), sy = (q.y() / q.w() * 0.5f + 0.5f) * static_cast<float>(opt.height);
        x0 = std::min(x0, sx);
        x1 = std::max(x1, sx);
        y0 = std::min(y0, sy);
        y1 = std::max(y1, sy);
      }
    }
    const int ix0 = std::clamp(static_cast<int>(std::floor(x0)) - 2, 0, opt.width);
    const int iy0 = std::clamp(static_cast<int>(std::floor(y0)) - 2, 0, opt.height);
    const int ix1 = std::clamp(static_cast<int>(std::ceil(x1)) + 2, 0, opt.width);
    const int iy1 = std::clamp(static_cast<int>(std::ceil(y1)) + 2, 0, opt.height);
    return {ix0, iy0, ix1 - ix0, iy1 - iy0};
  }

  // One rectangle for the net and frame, one per ball.
  std::vector<std::array<int, 4>> shadow_rects(const DrawList& list, const Vec3& light, const Mat4& view_proj) const {
    std::vector<std::array<int, 4>> out;
    Vec3 lo = Vec3::Constant(1e30f), hi = Vec3::Constant(-1e30f);
    auto grow = [&](const Vec3& p, float r) {
      lo = lo.cwiseMin(p - Vec3::Constant(r));
      hi = hi.cwiseMax(p + Vec3::Constant(r));
    };
    for (const Segment& seg : list.segments) {
      grow(seg.a, seg.radius);
      grow(seg.b, seg.radius);
    }
    for (const Knot& k : list.knots) grow(k.center, k.radius);
    for (const MeshInstance& mi : list.meshes) {
      // A mesh's box: its unit mesh (within [-1, 1]^3) through its transform.
      Vec3 mlo = Vec3::Constant(1e30f), mhi = Vec3::Constant(-1e30f);
      for (int k = 0; k < 8; ++k) {
        const Eigen::Vector4f c = mi.model * Eigen::Vector4f((k & 1) ? 1.0f : -1.0f, (k & 2) ? 1.0f : -1.0f, (k & 4) ? 1.0f : -1.0f, 1.0f);
        mlo = mlo.cwiseMin(c.head<3>());
        mhi = mhi.cwiseMax(c.head<3>());
      }
      if (mi.mesh == MeshKind::kBall && mi.textured) {
        out.push_back(shadow_rect(list, mlo, mhi, light, view_proj));
      } else {
        grow(mlo, 0.0f);
        grow(mhi, 0.0f);
      }
    }
    if (lo.x() <= hi.x()) out.push_back(shadow_rect(list, lo, hi, light, view_proj));
    return out;
  }

  Image draw(const DrawList& list, FrameTimings* timings) {
    const auto t0 = std::chrono::steady_clock::now();
    const Vec3 light = list.light_dir.normalized();
    const float aspect = static_cast<float>(opt.width) / static_cast<float>(opt.height);
    const Mat4 view = look_at(list.camera.eye, list.camera.target, list.camera.up);
    const Mat4 view_proj = perspective(list.camera.fov_deg, aspect, 0.05f, 400.0f) * view;

    // The shadow map covers the casters' bounding sphere, seen from the sun.
    const Vec3 center = 0.5f * (list.bounds_min + list.bounds_max);
    const float radius = std::max(0.5f * (list.bounds_max - list.bounds_min).norm(), 0.5f);
    const Mat4 light_view_proj =
        ortho(radius, 0.0f, 4.0f * radius) * look_at(center + 2.0f * radius * light, center, Vec3::UnitY());

    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.Disable(GL_CULL_FACE);
    gl.Enable(GL_MULTISAMPLE);

    // Shadow pass: depth of the casters from the sun.
    gl.BindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
    gl.Viewport(0, 0, opt.shadow_map, opt.shadow_map);
    gl.Clear(GL_DEPTH_BUFFER_BIT);
    gl.UseProgram(depth_prog);
    set(depth_prog, "u_light_view_proj", light_view_proj);
    draw_meshes(list, depth_prog, true);
    build_impostors(list, list.camera.eye, true, light);
    set(depth_prog, "u_model", Mat4(Mat4::Identity()));
    gl.BindVertexArray(impostor_vao);
    gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(impostors.size() / kImpostorFloats));

    auto lit = [&](GLuint prog, int unshadowed) {
      gl.UseProgram(prog);
      set(prog, "u_view_proj", view_proj);
      set(prog, "u_light_view_proj", light_view_proj);
      set(prog, "u_light_dir", light);
      set(prog, "u_eye", list.camera.eye);
      set(prog, "u_horizon_linear", linear(list.sky_horizon));
      gl.ActiveTexture(GL_TEXTURE1);
      gl.BindTexture(GL_TEXTURE_2D, shadow_tex);
      gl.Uniform1i(loc(prog, "u_shadow"), 1);
      gl.Uniform1i(loc(prog, "u_texture"), 0);
      gl.Uniform1i(loc(prog, "u_unshadowed"), unshadowed);
    };
    auto ground_quad = [&](GLuint prog) {
      Mat4 ground_model = Mat4::Identity();
      ground_model(1, 3) = list.ground_y;
      set(prog, "u_model", ground_model);
      set(prog, "u_normal_matrix", Mat4(Mat4::Identity()));
      set(prog, "u_tint_linear", Vec3(1, 1, 1));
      gl.Uniform1i(loc(prog, "u_textured"), 1);
      gl.Uniform1f(loc(prog, "u_shininess"), 0.0f);
      gl.Uniform1f(loc(prog, "u_uv_scale"), 1.0f / list.ground_tile_m);
      gl.ActiveTexture(GL_TEXTURE0);
      gl.BindTexture(GL_TEXTURE_2D, ground_tex);
      gl.BindVertexArray(ground.vao);
      gl.DrawElementsInstanced(GL_TRIANGLES, ground.count, GL_UNSIGNED_INT, nullptr, 1);
    };

    // The background, the ground in full sun and the sky behind it, depends
    // on the camera, the sun and the ground alone: drawn once, then copied
    // into each frame. Most of the screen is ground or sky, and shading it
    // was half of a frame's drawing on llvmpipe.
    const std::vector<float> key = background_key_of(list);
    if (key != background_key) {
      gl.BindFramebuffer(GL_FRAMEBUFFER, background_fbo);
      gl.Viewport(0, 0, opt.width, opt.height);
      gl.ClearColor(list.sky_horizon.x(), list.sky_horizon.y(), list.sky_horizon.z(), 1.0f);
      gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      lit(mesh_prog, 1);
      ground_quad(mesh_prog);
      draw_sky(list, view_proj);
      // The ground's light in full sun and in full shadow, per pixel centre
      // (where the frame's shading samples it too).
      gl.Disable(GL_DEPTH_TEST);
      lit(mesh_prog, 1);  // the sky's program was the last in use
      gl.Uniform1i(loc(mesh_prog, "u_linear_out"), 1);
      for (const auto& [fbo, unshadowed] : {std::pair{lit_fbo, 1}, std::pair{dark_fbo, 2}}) {
        gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
        // Alpha (the fog) -1 marks a pixel whose centre the ground misses:
        // the ground's antialiased far edge, where ground_prog leaves the
        // background as it is.
        gl.ClearColor(0.0f, 0.0f, 0.0f, -1.0f);
        gl.Clear(GL_COLOR_BUFFER_BIT);
        gl.Uniform1i(loc(mesh_prog, "u_unshadowed"), unshadowed);
        ground_quad(mesh_prog);
      }
      gl.Uniform1i(loc(mesh_prog, "u_linear_out"), 0);
      gl.Enable(GL_DEPTH_TEST);
      background_key = key;
    }
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, background_fbo);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, msaa_fbo);
    gl.BlitFramebuffer(0, 0, opt.width, opt.height, 0, 0, opt.width, opt.height,
                       GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    gl.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
    gl.Viewport(0, 0, opt.width, opt.height);

    // The ground again, with its shadows, where they can fall: the same quad
    // (so the same depths, and the same pixels where no shadow falls), cut to
    // the screen rectangles around the net's and frame's shadow and each
    // ball's. (One rectangle round them all grew to a third of the screen
    // while a ball flew.) Where rectangles overlap, the pixels come out the
    // same twice.
    gl.Enable(GL_SCISSOR_TEST);
    gl.DepthFunc(GL_LEQUAL);
    lit(ground_prog, 0);
    gl.ActiveTexture(GL_TEXTURE2);
    gl.BindTexture(GL_TEXTURE_2D, lit_tex);
    gl.ActiveTexture(GL_TEXTURE3);
    gl.BindTexture(GL_TEXTURE_2D, dark_tex);
    gl.Uniform1i(loc(ground_prog, "u_lit"), 2);
    gl.Uniform1i(loc(ground_prog, "u_dark"), 3);
    for (const std::array<int, 4>& rect : shadow_rects(list, light, view_proj)) {
      if (rect[2] <= 0 || rect[3] <= 0) continue;
      gl.Scissor(rect[0], rect[1], rect[2], rect[3]);
      ground_quad(ground_prog);
    }
    gl.DepthFunc(GL_LESS);
    gl.Disable(GL_SCISSOR_TEST);

    lit(mesh_prog, 0);
    draw_meshes(list, mesh_prog, false);
    lit(impostor_prog, 0);
    build_impostors(list, list.camera.eye, false, light);
    gl.BindVertexArray(impostor_vao);
    gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(impostors.size() / kImpostorFloats));

    // Resolve and read back (GL rows run bottom to top).
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo);
    gl.BlitFramebuffer(0, 0, opt.width, opt.height, 0, 0, opt.width, opt.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo);
    if (timings) gl.Finish();
    const auto t1 = std::chrono::steady_clock::now();
    Image img;
    img.width = opt.width;
    img.height = opt.height;
    img.rgba.resize(static_cast<std::size_t>(opt.width) * opt.height * 4);
    std::vector<std::uint8_t> flipped(img.rgba.size());
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, opt.width, opt.height, GL_RGBA, GL_UNSIGNED_BYTE, flipped.data());
    const std::size_t stride = static_cast<std::size_t>(opt.width) * 4;
    for (int y = 0; y < opt.height; ++y)
      std::copy_n(flipped.data() + static_cast<std::size_t>(opt.height - 1 - y) * stride, stride, img.row(y));
    const GLenum err = gl.GetError();
    if (err != GL_NO_ERROR) throw GlError("OpenGL error " + std::to_string(err) + " while drawing a frame");
    if (timings) {
      const auto t2 = std::chrono::steady_clock::now();
      timings->draw_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
      timings->readback_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
    }
    return img;
  }
};

Renderer::Renderer(const GlContext& ctx, const RenderAssets& assets, RenderOptions options)
    : impl_(std::make_unique<Impl>(ctx, assets, options)) {}
Renderer::~Renderer() = default;
Image Renderer::draw(const DrawList& list, FrameTimings* timings) { return impl_->draw(list, timings); }
std::string Renderer::gl_renderer() const {
  return reinterpret_cast<const char*>(impl_->gl.GetString(GL_RENDERER));
}
std::string Renderer::gl_version() const { return reinterpret_cast<const char*>(impl_->gl.GetString(GL_VERSION)); }

}  // namespace swish::render
