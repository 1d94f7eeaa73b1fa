// A string (a tube) or a knot (a sphere), shaded from its rebuilt normal,
// at the depth of its rebuilt surface: the quad lies through the centre, and
// the surface's nearer half is the radius (|e3|) nearer at the middle. So a
// knot at a frame joint stays inside the joint, and a string enters a bar
// where it meets it.
in vec3 v_world; in vec3 v_e1; in vec3 v_e2; in vec3 v_e3; in vec2 v_coord; in vec3 v_color; in vec4 v_light;
uniform mat4 u_view_proj;
out vec4 color;
void main() {
  float r2 = dot(v_coord, v_coord);
  if (r2 > 1.0) discard;
  float z = sqrt(1.0 - r2);
  vec3 surface = v_world + v_e3 * z;
  vec4 clip = u_view_proj * vec4(surface, 1.0);
  gl_FragDepth = 0.5 + 0.5 * clip.z / clip.w;
  vec3 n = normalize(v_e1 * v_coord.x + v_e2 * v_coord.y + v_e3 * z);
  color = vec4(shade(v_color, n, surface, v_light, 24.0), 1.0);
}
