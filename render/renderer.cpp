#include "render/renderer.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <functional>
#include <limits>
#include <stdexcept>
#include <vector>

#include "render/camera.hpp"
#include "render/gl_api.hpp"
#include "render/gpu_resources.hpp"
#include "render/impostors.hpp"
#include "render/mesh_lod.hpp"
#include "render/shader_program.hpp"
#include "render/shadow_rects.hpp"

namespace swish::render {

namespace {

using Mat4 = Eigen::Matrix4f;
using Vec3 = Eigen::Vector3f;

// sRGB colour -> linear (the shaders light in linear space).
Vec3 linear(const Vec3& c) { return c.array().pow(2.2f).matrix(); }

// What every pass of a frame is drawn with.
struct FrameView {
  Vec3 light;  // towards the sun, normalised
  Mat4 view_proj, light_view_proj;
};

// Everything the cached background depends on.
std::vector<float> background_key_of(const DrawList& l) {
  const auto& c = l.camera;
  return {c.eye.x(),         c.eye.y(),     c.eye.z(),      c.target.x(),  c.target.y(),      c.target.z(),
          c.up.x(),          c.up.y(),      c.up.z(),       c.fov_deg,     l.light_dir.x(),   l.light_dir.y(),
          l.light_dir.z(),   l.sky_top.x(), l.sky_top.y(),  l.sky_top.z(), l.sky_horizon.x(), l.sky_horizon.y(),
          l.sky_horizon.z(), l.ground_y,    l.ground_tile_m};
}

// The programs, from render/shaders/ (shader_program.hpp's table).
struct Programs {
  GlObject mesh, impostor, ground, depth, impostor_depth, sky;
  explicit Programs(const Gl& gl, const RendererPrograms& p = {})
      : mesh(build(gl, p.mesh)),
        impostor(build(gl, p.impostor)),
        ground(build(gl, p.ground)),
        depth(build(gl, p.depth)),
        impostor_depth(build(gl, p.impostor_depth)),
        sky(build(gl, p.sky)) {}
  static GlObject build(const Gl& gl, const ProgramFiles& files) {
    return build_program(gl, files.vertex, files.fragment);
  }
};

}  // namespace

struct Renderer::Impl {
  // Declared first so that it goes last: every handle below deletes through it.
  Gl gl;
  RenderOptions opt;
  Programs programs;
  GpuMesh ball, cylinder, ground;
  std::vector<GpuMesh> shapes;
  GlObject ball_texture, ground_texture;
  GlObject impostor_vao, impostor_vbo, impostor_ibo, empty_vao;
  std::size_t impostor_quads = 0;  // how many quads impostor_ibo holds triangles for
  std::vector<float> impostors;
  // The frame, multisampled, and where it is resolved to.
  MultisampledTarget frame;
  ResolveTarget resolved;
  // The background (the ground in full sun, and the sky) as last drawn,
  // multisampled like the frame, and what it was drawn for.
  MultisampledTarget background;
  std::vector<float> background_key;
  // The ground's light in full sun and in full shadow, per pixel, for the
  // shadowed ground's program.
  TextureTarget sunlit_ground, shadowed_ground;
  TextureTarget shadow_map;
  bool submitted = false;  // a frame submitted and not yet taken

  Impl(const GlContext& ctx, const RenderAssets& assets, RenderOptions o) : gl(ctx), opt(checked(o)), programs(gl) {
    ball = upload_mesh(gl, assets.ball);
    cylinder = upload_mesh(gl, assets.cylinder);
    ground = upload_mesh(gl, ground_plane());
    for (const Mesh& m : assets.shapes) shapes.push_back(upload_mesh(gl, m));
    ball_texture = upload_texture(gl, assets.ball_texture);
    ground_texture = upload_texture(gl, assets.ground_texture);
    empty_vao = GlObject(gl, GlKind::kVertexArray);
    impostor_vao = GlObject(gl, GlKind::kVertexArray);
    impostor_vbo = GlObject(gl, GlKind::kBuffer);
    impostor_ibo = GlObject(gl, GlKind::kBuffer);
    gl.BindVertexArray(impostor_vao.id());
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, impostor_ibo.id());  // the vertex array's own
    gl.BindBuffer(GL_ARRAY_BUFFER, impostor_vbo.id());
    const int sizes[7] = {3, 3, 3, 3, 2, 3, 1};
    int offset = 0;
    for (int a = 0; a < 7; ++a) {
      gl.EnableVertexAttribArray(static_cast<GLuint>(a));
      gl.VertexAttribPointer(static_cast<GLuint>(a), sizes[a], GL_FLOAT, GL_FALSE, kImpostorFloats * 4,
                             reinterpret_cast<void*>(static_cast<std::size_t>(offset) * 4));
      offset += sizes[a];
    }
    // 0 asks for no multisampling; 1 would be rounded up (llvmpipe gives 4).
    const int samples = opt.samples <= 1 ? 0 : opt.samples;
    frame = multisampled_target(gl, opt.width, opt.height, samples, "multisampled");
    background = multisampled_target(gl, opt.width, opt.height, samples, "background");
    sunlit_ground = float_target(gl, opt.width, opt.height, "sunlit ground");
    shadowed_ground = float_target(gl, opt.width, opt.height, "shadowed ground");
    resolved = resolve_target(gl, opt.width, opt.height);
    shadow_map = shadow_map_target(gl, opt.shadow_map);
  }

  static RenderOptions checked(RenderOptions o) {
    if (o.width < 2 || o.height < 2) throw std::invalid_argument("the image must be at least 2 x 2 pixels");
    return o;
  }

  GLint loc(const GlObject& p, const char* name) const { return gl.GetUniformLocation(p.id(), name); }
  void set(const GlObject& p, const char* name, const Mat4& m) const {
    gl.UniformMatrix4fv(loc(p, name), 1, GL_FALSE, m.data());
  }
  void set(const GlObject& p, const char* name, const Vec3& v) const { gl.Uniform3fv(loc(p, name), 1, v.data()); }
  void set(const GlObject& p, const char* name, int v) const { gl.Uniform1i(loc(p, name), v); }
  void set(const GlObject& p, const char* name, float v) const { gl.Uniform1f(loc(p, name), v); }

  // Builds, uploads and draws a set of impostors (all by default) with the
  // program in use.
  void draw_impostors(const DrawList& list, const Facing& facing, ImpostorSet which = ImpostorSet::kAll) {
    build_impostors(list, facing, impostors, which);
    upload_impostors();
    draw_quads(0, impostors.size() / kImpostorFloats / 4);
  }
  // The built quads to the vertex buffer (their triangles uploaded once for
  // as many quads as ever drawn).
  void upload_impostors() {
    const std::size_t quads = impostors.size() / kImpostorFloats / 4;
    gl.BindVertexArray(impostor_vao.id());
    if (quads > impostor_quads) {
      impostor_quads = std::max(quads, 2 * impostor_quads);
      const std::vector<std::uint32_t> index = quad_triangles(impostor_quads);
      gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(index.size() * 4), index.data(), GL_STATIC_DRAW);
    }
    gl.BindBuffer(GL_ARRAY_BUFFER, impostor_vbo.id());
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(impostors.size() * 4), impostors.data(), GL_STREAM_DRAW);
  }
  // Quads [first, first + count) of those uploaded.
  void draw_quads(std::size_t first, std::size_t count) {
    if (count == 0) return;
    gl.BindVertexArray(impostor_vao.id());
    gl.DrawElementsInstanced(GL_TRIANGLES, static_cast<GLsizei>(6 * count), GL_UNSIGNED_INT,
                             reinterpret_cast<void*>(first * 6 * sizeof(std::uint32_t)), 1);
  }

  // The least clip w of a mesh's bounds' corners under `clip` (where the
  // mesh comes nearest; 0 if any is behind the eye).
  static float nearest_w(const Mat4& clip, const GpuMesh& g) {
    float w = std::numeric_limits<float>::infinity();
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector4f corner((c & 1) ? g.hi.x() : g.lo.x(), (c & 2) ? g.hi.y() : g.lo.y(),
                                   (c & 4) ? g.hi.z() : g.lo.z(), 1.0f);
      w = std::min(w, (clip * corner).w());
    }
    return std::max(w, 0.0f);
  }

  // The meshes with the program in use, each at the coarsest level whose
  // deviation stays within a quarter of the target's pixel where it is: a
  // pixel there is `per_w` times the clip w of `proj` (the camera's pixel,
  // or the sun's texel with w = 1).
  void draw_meshes(const DrawList& list, const GlObject& prog, bool shadow_pass, const Mat4& proj, float per_w) {
    // The meshes are closed (a cylinder's ends sit inside its joints), so
    // their far sides need no shading: llvmpipe shades thin slivers (a
    // cylinder's sides, seen from afar) in whole 4 x 4 blocks, and culling
    // them took a sixth off a frame's drawing (measured).
    gl.Enable(GL_CULL_FACE);
    gl.CullFace(GL_BACK);
    for (const MeshInstance& mi : list.meshes) {
      const GpuMesh& g = mi.mesh == MeshKind::kBall       ? ball
                         : mi.mesh == MeshKind::kCylinder ? cylinder
                                                          : shapes.at(static_cast<std::size_t>(mi.shape));
      set(prog, "u_model", mi.model);
      if (!shadow_pass) {
        Mat4 normal = Mat4::Identity();
        normal.block<3, 3>(0, 0) = mi.model.block<3, 3>(0, 0).inverse().transpose();
        set(prog, "u_normal_matrix", normal);
        set(prog, "u_tint_linear", linear(mi.material.tint));
        set(prog, "u_textured", mi.material.texture == Texture::kNone ? 0 : 1);
        set(prog, "u_shininess", mi.material.shininess);
        set(prog, "u_uv_scale", 1.0f);
        gl.ActiveTexture(GL_TEXTURE0);
        gl.BindTexture(GL_TEXTURE_2D, texture_of(mi.material.texture));
      }
      const Vec3 axis_scale = mi.model.block<3, 3>(0, 0).colwise().norm().transpose();
      const float pixel = nearest_w(proj * mi.model, g) * per_w;
      const GpuMesh::Level& level = g.levels[pick_level(g.errors, axis_scale, pixel)];
      gl.BindVertexArray(g.vao.id());
      gl.DrawElementsInstanced(GL_TRIANGLES, level.count, GL_UNSIGNED_INT,
                               reinterpret_cast<void*>(static_cast<std::size_t>(level.first) * 4), 1);
    }
    gl.Disable(GL_CULL_FACE);
  }

  GLuint texture_of(Texture t) const {
    switch (t) {
      case Texture::kNone:
        return ball_texture.id();  // bound, never sampled
      case Texture::kBall:
        return ball_texture.id();
    }
    return 0;
  }

  // Makes a lit program current with what every lit surface reads.
  void use_lit(const GlObject& prog, const DrawList& list, const FrameView& f, int unshadowed) {
    gl.UseProgram(prog.id());
    set(prog, "u_view_proj", f.view_proj);
    set(prog, "u_light_view_proj", f.light_view_proj);
    set(prog, "u_light_dir", f.light);
    set(prog, "u_eye", list.camera.eye);
    set(prog, "u_horizon_linear", linear(list.sky_horizon));
    gl.ActiveTexture(GL_TEXTURE1);
    gl.BindTexture(GL_TEXTURE_2D, shadow_map.texture.id());
    set(prog, "u_shadow", 1);
    gl.ActiveTexture(GL_TEXTURE0);
    set(prog, "u_texture", 0);
    set(prog, "u_unshadowed", unshadowed);
    set(prog, "u_one_tap", 0);
  }

  // The ground's quad with the program in use.
  void draw_ground(const GlObject& prog, const DrawList& list) {
    Mat4 ground_model = Mat4::Identity();
    ground_model(1, 3) = list.ground_y;
    set(prog, "u_model", ground_model);
    set(prog, "u_normal_matrix", Mat4(Mat4::Identity()));
    set(prog, "u_tint_linear", Vec3(1, 1, 1));
    set(prog, "u_textured", 1);
    set(prog, "u_shininess", 0.0f);
    set(prog, "u_uv_scale", 1.0f / list.ground_tile_m);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, ground_texture.id());
    gl.BindVertexArray(ground.vao.id());
    gl.DrawElementsInstanced(GL_TRIANGLES, ground.levels[0].count, GL_UNSIGNED_INT, nullptr, 1);
  }

  // The sky at the far plane, where nothing else was drawn.
  void draw_sky(const DrawList& list, const Mat4& view_proj) {
    gl.DepthFunc(GL_LEQUAL);
    gl.DepthMask(GL_FALSE);
    gl.UseProgram(programs.sky.id());
    set(programs.sky, "u_inv_view_proj", Mat4(view_proj.inverse()));
    set(programs.sky, "u_top", list.sky_top);
    set(programs.sky, "u_horizon", list.sky_horizon);
    set(programs.sky, "u_light_dir", Vec3(list.light_dir.normalized()));
    gl.BindVertexArray(empty_vao.id());
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.DepthMask(GL_TRUE);
    gl.DepthFunc(GL_LESS);
  }

  // A pixel's size in the world at eye depth w is w times this.
  float pixel_per_w(const DrawList& list) const {
    const float fov = list.camera.fov_deg * 3.14159265f / 180.0f;
    return 2.0f * std::tan(0.5f * fov) / static_cast<float>(opt.height);
  }

  // Pass 1, shadow: the casters' depth from the sun (strings and knots
  // thinner than a texel and a half drawn that wide, on their share of the
  // texels: impostor_size.glsl, impostor_shadow.frag).
  void shadow_pass(const DrawList& list, const FrameView& f) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, shadow_map.fbo.id());
    gl.Viewport(0, 0, opt.shadow_map, opt.shadow_map);
    gl.Clear(GL_DEPTH_BUFFER_BIT);
    gl.UseProgram(programs.depth.id());
    set(programs.depth, "u_light_view_proj", f.light_view_proj);
    // A texel's size in the world: the sun's projection is orthographic
    // (w = 1), its first row the light box's half-width's inverse.
    const float texel = 2.0f / (static_cast<float>(opt.shadow_map) * f.light_view_proj.row(0).head<3>().norm());
    draw_meshes(list, programs.depth, true, f.light_view_proj, texel);
    gl.UseProgram(programs.impostor_depth.id());
    set(programs.impostor_depth, "u_light_view_proj", f.light_view_proj);
    set(programs.impostor_depth, "u_texel", texel);
    set(programs.impostor_depth, "u_view_proj", f.view_proj);
    set(programs.impostor_depth, "u_pixel_per_w", pixel_per_w(list));
    draw_impostors(list, {f.light, true});
  }

  // Pass 2, background: the ground in full sun and the sky behind it depend
  // on the camera, the sun and the ground alone, so they are drawn when one
  // of those changes and copied into each frame. Most of the screen is
  // ground or sky, and shading it was half of a frame's drawing on
  // llvmpipe. With them, the ground's light in full sun and in full shadow
  // per pixel centre (where the frame's shading samples it too).
  void background_pass(const DrawList& list, const FrameView& f) {
    std::vector<float> key = background_key_of(list);
    if (key != background_key) {
      gl.BindFramebuffer(GL_FRAMEBUFFER, background.fbo.id());
      gl.Viewport(0, 0, opt.width, opt.height);
      gl.ClearColor(list.sky_horizon.x(), list.sky_horizon.y(), list.sky_horizon.z(), 1.0f);
      gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      use_lit(programs.mesh, list, f, 1);
      draw_ground(programs.mesh, list);
      draw_sky(list, f.view_proj);
      gl.Disable(GL_DEPTH_TEST);
      use_lit(programs.mesh, list, f, 1);  // the sky's program was the last in use
      set(programs.mesh, "u_linear_out", 1);
      for (const auto& [target, unshadowed] : {std::pair{&sunlit_ground, 1}, std::pair{&shadowed_ground, 2}}) {
        gl.BindFramebuffer(GL_FRAMEBUFFER, target->fbo.id());
        // Alpha (the fog) -1 marks a pixel whose centre the ground misses:
        // the ground's antialiased far edge, where ground.frag leaves the
        // background as it is.
        gl.ClearColor(0.0f, 0.0f, 0.0f, -1.0f);
        gl.Clear(GL_COLOR_BUFFER_BIT);
        set(programs.mesh, "u_unshadowed", unshadowed);
        draw_ground(programs.mesh, list);
      }
      set(programs.mesh, "u_linear_out", 0);
      gl.Enable(GL_DEPTH_TEST);
      background_key = std::move(key);
    }
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, background.fbo.id());
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, frame.fbo.id());
    gl.BlitFramebuffer(0, 0, opt.width, opt.height, 0, 0, opt.width, opt.height,
                       GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  }

  // Pass 3, shadowed ground: the ground again where shadows can fall, the
  // same quad (so the same depths, and the same pixels where no shadow
  // falls) cut to the screen rectangles of render/shadow_rects.hpp. Where
  // rectangles overlap, the pixels come out the same twice.
  void shadowed_ground_pass(const DrawList& list, const FrameView& f) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, frame.fbo.id());
    gl.Viewport(0, 0, opt.width, opt.height);
    gl.Enable(GL_SCISSOR_TEST);
    gl.DepthFunc(GL_LEQUAL);
    use_lit(programs.ground, list, f, 0);
    gl.ActiveTexture(GL_TEXTURE2);
    gl.BindTexture(GL_TEXTURE_2D, sunlit_ground.texture.id());
    gl.ActiveTexture(GL_TEXTURE3);
    gl.BindTexture(GL_TEXTURE_2D, shadowed_ground.texture.id());
    set(programs.ground, "u_lit", 2);
    set(programs.ground, "u_dark", 3);
    for (const ScreenRect& rect : shadow_rects(list, f.light, f.view_proj, opt.width, opt.height)) {
      if (rect.width <= 0 || rect.height <= 0) continue;
      gl.Scissor(rect.x, rect.y, rect.width, rect.height);
      draw_ground(programs.ground, list);
    }
    gl.DepthFunc(GL_LESS);
    gl.Disable(GL_SCISSOR_TEST);
  }

  // Pass 4, solid scene: the meshes, then the frame's joints (sphere
  // impostors, under MSAA like the meshes they join).
  void scene_pass(const DrawList& list, const FrameView& f) {
    use_lit(programs.mesh, list, f, 0);
    draw_meshes(list, programs.mesh, false, f.view_proj, pixel_per_w(list));
    use_impostors(list, f, 0.0f);
    set(programs.impostor, "u_single_sample", opt.samples <= 1 ? 1 : 0);
    // Joints thinner than a pixel are drawn a pixel and a half wide and
    // cover only their share of its samples (impostor.frag). The alpha
    // written stays 1 (frames are opaque).
    gl.Enable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    draw_impostors(list, {list.camera.eye, false}, ImpostorSet::kJoints);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.Disable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  }

  // The impostors' program, current, for the camera.
  void use_impostors(const DrawList& list, const FrameView& f, float fringe) {
    use_lit(programs.impostor, list, f, 0);
    set(programs.impostor, "u_pixel_per_w", pixel_per_w(list));
    set(programs.impostor, "u_one_tap", 1);
    set(programs.impostor, "u_fringe", fringe);
    set(programs.impostor, "u_analytic", fringe > 0.0f ? 1 : 0);
    set(programs.impostor, "u_knot_layer", -1);
  }

  // Pass 5, resolve: the samples averaged into the single-sampled target.
  void resolve_pass() {
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, frame.fbo.id());
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved.fbo.id());
    gl.BlitFramebuffer(0, 0, opt.width, opt.height, 0, 0, opt.width, opt.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }

  // Pass 6, the net: its strings and knots over the resolved frame,
  // single-sampled, each fragment's alpha the share of the pixel it covers
  // (impostor.frag), so that 4x MSAA's per-sample raster and resolve are
  // not paid for the net's thousands of thin quads. They are tested
  // against the solid scene's depth (the ground, the meshes and the joints
  // drawn again, depth alone, at the pixels' centres) and blended in the
  // order drawn, writing no depth: where two strings cross, the one drawn
  // later is on top (the net's strings are alike; what they pass behind,
  // a ball or a bar, hides them).
  void net_pass(const DrawList& list, const FrameView& f) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, resolved.fbo.id());
    gl.Viewport(0, 0, opt.width, opt.height);
    gl.Clear(GL_DEPTH_BUFFER_BIT);
    gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    gl.UseProgram(programs.depth.id());
    set(programs.depth, "u_light_view_proj", f.view_proj);
    draw_ground(programs.depth, list);
    draw_meshes(list, programs.depth, true, f.view_proj, pixel_per_w(list));
    use_impostors(list, f, 0.0f);
    draw_impostors(list, {list.camera.eye, false}, ImpostorSet::kJoints);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    use_impostors(list, f, 0.5f);
    gl.DepthMask(GL_FALSE);
    gl.Enable(GL_BLEND);
    gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    // The net's knots come first in its quads (build_impostors): those no
    // wider than their strings, the strings, then the wider knots over them.
    const std::size_t knots = build_impostors(list, {list.camera.eye, false}, impostors, ImpostorSet::kNet);
    upload_impostors();
    const std::size_t quads = impostors.size() / kImpostorFloats / 4;
    set(programs.impostor, "u_knot_layer", 0);
    draw_quads(0, knots);
    draw_quads(knots, quads - knots);
    set(programs.impostor, "u_knot_layer", 1);
    draw_quads(0, knots);
    gl.Disable(GL_BLEND);
    gl.DepthMask(GL_TRUE);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  }

  // Pass 7, read-back: the resolved pixels, top row first (GL's rows run
  // bottom to top).
  Image read_back() {
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, resolved.fbo.id());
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
    return img;
  }

  // Every pass of a frame, up to the resolved image (each pass finished and
  // timed when `timings` asks for it by pass).
  void issue(const DrawList& list, FrameTimings* timings) {
    const Vec3 light = list.light_dir.normalized();
    const float aspect = static_cast<float>(opt.width) / static_cast<float>(opt.height);
    const FrameView f{light, camera_view_proj(list.camera, aspect),
                      light_view_proj(list.bounds_min, list.bounds_max, light)};
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.Disable(GL_CULL_FACE);
    gl.Enable(GL_MULTISAMPLE);
    // Each pass's time, when asked for: the pass finished, then timed.
    FrameTimings* by_pass = timings && timings->by_pass ? timings : nullptr;
    auto last = std::chrono::steady_clock::now();
    const std::function<void(double*)> lap = [&](double* into) {
      if (!by_pass) return;
      gl.Finish();
      const auto now = std::chrono::steady_clock::now();
      *into = std::chrono::duration<double, std::milli>(now - last).count();
      last = now;
    };
    shadow_pass(list, f);
    lap(by_pass ? &by_pass->shadow_ms : nullptr);
    background_pass(list, f);
    lap(by_pass ? &by_pass->background_ms : nullptr);
    shadowed_ground_pass(list, f);
    lap(by_pass ? &by_pass->ground_ms : nullptr);
    scene_pass(list, f);
    lap(by_pass ? &by_pass->meshes_ms : nullptr);
    resolve_pass();
    lap(by_pass ? &by_pass->resolve_ms : nullptr);
    net_pass(list, f);
    lap(by_pass ? &by_pass->impostors_ms : nullptr);
  }

  Image draw(const DrawList& list, FrameTimings* timings) {
    const auto t0 = std::chrono::steady_clock::now();
    issue(list, timings);
    if (timings) {
      gl.BindFramebuffer(GL_READ_FRAMEBUFFER, resolved.fbo.id());
      gl.Finish();
    }
    const auto t1 = std::chrono::steady_clock::now();
    Image img = take();
    if (timings) {
      const auto t2 = std::chrono::steady_clock::now();
      timings->draw_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
      timings->readback_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
    }
    return img;
  }

  // The frame's GL work handed to llvmpipe's threads, which rasterize it
  // while the caller goes on (the next frame's simulation); take() waits.
  void submit(const DrawList& list) {
    issue(list, nullptr);
    gl.Flush();
    submitted = true;
  }

  Image take() {
    submitted = false;
    Image img = read_back();
    const GLenum err = gl.GetError();
    if (err != GL_NO_ERROR) throw GlError("OpenGL error " + std::to_string(err) + " while drawing a frame");
    return img;
  }
};

Renderer::Renderer(const GlContext& ctx, const RenderAssets& assets, RenderOptions options)
    : impl_(std::make_unique<Impl>(ctx, assets, options)) {}
Renderer::~Renderer() = default;
Image Renderer::draw(const DrawList& list, FrameTimings* timings) {
  if (impl_->submitted) throw std::logic_error("Renderer::draw: a submitted frame was not taken");
  return impl_->draw(list, timings);
}
void Renderer::submit(const DrawList& list) {
  if (impl_->submitted) throw std::logic_error("Renderer::submit: the frame before was not taken");
  impl_->submit(list);
}
Image Renderer::take() {
  if (!impl_->submitted) throw std::logic_error("Renderer::take: no frame was submitted");
  return impl_->take();
}
int shadow_map_for(int width, int height) {
  int size = 512;
  while (size < 4096 && size < 1.6 * std::max(width, height)) size *= 2;
  return size;
}

double Renderer::aspect() const { return static_cast<double>(impl_->opt.width) / impl_->opt.height; }
std::string Renderer::gl_renderer() const { return reinterpret_cast<const char*>(impl_->gl.GetString(GL_RENDERER)); }
std::string Renderer::gl_version() const { return reinterpret_cast<const char*>(impl_->gl.GetString(GL_VERSION)); }

}  // namespace swish::render
