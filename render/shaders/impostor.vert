// Impostors: the fragment rebuilds the normal of a tube (coord.y = 0) or a
// sphere from the quad's frame: n = e1 x + e2 y + e3 sqrt(1 - x^2 - y^2).
// The drawn size and coverage come from impostor_size.glsl; the net's
// strings and knots (u_fringe 0.5) get a quad half a pixel wider all round,
// where the fragment works out how much of the pixel the edge covers.
uniform mat4 u_light_view_proj;
uniform float u_fringe;  // pixels the quad reaches past the surface
out vec3 v_world; out vec3 v_e1; out vec3 v_e2; out vec3 v_e3; out vec2 v_coord; out vec3 v_color; out vec4 v_light;
out float v_coverage; out float v_px;
void main() {
  Sized s = size_impostor(u_view_proj, u_pixel_per_w, u_fringe);
  v_world = s.pos; v_e1 = a_e1 * s.scale; v_e2 = a_e2 * s.scale; v_e3 = a_e3 * s.scale;
  v_coord = a_coord * s.extent; v_color = a_color; v_coverage = s.coverage; v_px = s.px;
  v_light = u_light_view_proj * vec4(s.pos, 1.0);
  gl_Position = s.culled ? vec4(2.0, 2.0, 2.0, 1.0) : u_view_proj * vec4(s.pos, 1.0);
}
