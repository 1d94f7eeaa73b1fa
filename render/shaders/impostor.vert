// Impostors: the fragment rebuilds the normal of a tube (coord.y = 0) or a
// sphere from the quad's frame: n = e1 x + e2 y + e3 sqrt(1 - x^2 - y^2).
// The drawn size and coverage come from impostor_size.glsl; the net's
// strings and knots (u_fringe 0.5) get a quad half a pixel wider all round,
// where the fragment works out how much of the pixel the edge covers.
uniform mat4 u_light_view_proj;
uniform float u_fringe;  // pixels the quad reaches past the surface
// The net's knots in two layers, as the net is blended in the order drawn:
// 0, a knot no wider than a quarter more than its strings, drawn before
// them (they hide it, as a sphere of their radius is hidden where they
// cross it); 1, a wider one, drawn after them, as much of it as would show
// over them (a bead). -1: all, as they are.
uniform int u_knot_layer;
out vec3 v_world; out vec3 v_e1; out vec3 v_e2; out vec3 v_e3; out vec2 v_coord; out vec3 v_color; out vec4 v_light;
out float v_coverage; out float v_px;
void main() {
  Sized s = size_impostor(u_view_proj, u_pixel_per_w, u_fringe);
  bool knot = dot(a_e2, a_e2) > 0.0;
  float drawn = s.scale * length(a_e1);
  bool over = drawn > 1.25 * a_shrink_to;
  if (u_knot_layer == 1 && knot) {
    // A bead over the strings shows where its sphere is nearer than their
    // tubes (radius r): within sqrt(R^2 - r^2) of its centre along them.
    float seen = sqrt(max(drawn * drawn - a_shrink_to * a_shrink_to, 0.0));
    float pixel = s.px * drawn;
    vec3 centre = a_pos - a_e1 * a_coord.x - a_e2 * a_coord.y;
    s.scale *= seen / drawn;
    s.extent = (seen + u_fringe * pixel) / seen;
    s.px = pixel / seen;
    s.pos = centre + (a_pos - centre) * (s.scale * s.extent);
  }
  v_world = s.pos; v_e1 = a_e1 * s.scale; v_e2 = a_e2 * s.scale; v_e3 = a_e3 * s.scale;
  v_coord = a_coord * s.extent; v_color = a_color; v_coverage = s.coverage; v_px = s.px;
  v_light = u_light_view_proj * vec4(s.pos, 1.0);
  bool other_layer = u_knot_layer >= 0 && knot && over != (u_knot_layer == 1);
  gl_Position = s.culled || other_layer ? vec4(2.0, 2.0, 2.0, 1.0) : u_view_proj * vec4(s.pos, 1.0);
}
