// A string (a tube) or a knot (a sphere), shaded from its rebuilt normal.
in vec3 v_world; in vec3 v_e1; in vec3 v_e2; in vec3 v_e3; in vec2 v_coord; in vec3 v_color; in vec4 v_light;
out vec4 color;
void main() {
  float r2 = dot(v_coord, v_coord);
  if (r2 > 1.0) discard;
  vec3 n = normalize(v_e1 * v_coord.x + v_e2 * v_coord.y + v_e3 * sqrt(1.0 - r2));
  color = vec4(shade(v_color, n, v_world, v_light, 24.0), 1.0);
}
