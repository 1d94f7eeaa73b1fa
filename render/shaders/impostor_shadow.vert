// The impostors in the shadow map: quads facing the sun, sized as in the
// scene but against the map's texel (impostor_size.glsl; the sun's
// projection is orthographic, w = 1).
uniform mat4 u_light_view_proj;
out vec2 v_coord;
out float v_coverage;
void main() {
  Sized s = size_impostor(u_light_view_proj);
  v_coord = a_coord;
  v_coverage = s.coverage;
  gl_Position = u_light_view_proj * vec4(s.pos, 1.0);
}
