// The impostors in the shadow map: quads facing the sun, sized as in the
// scene but against the map's texel (impostor_size.glsl; the sun's
// projection is orthographic, w = 1), knots shrunk as the camera sees them.
uniform mat4 u_light_view_proj;
uniform float u_texel;  // the map's texel in the world
out vec2 v_coord;
out float v_coverage;
void main() {
  Sized s = size_impostor(u_light_view_proj, u_texel, 0.0);
  v_coord = a_coord;
  v_coverage = s.coverage;
  gl_Position = s.culled ? vec4(2.0, 2.0, 2.0, 1.0) : u_light_view_proj * vec4(s.pos, 1.0);
}
