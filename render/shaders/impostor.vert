// Impostors: a quad per string or knot; the fragment rebuilds the normal of a
// tube (coord.y = 0) or a sphere from the quad's frame: n = e1 x + e2 y + e3 sqrt(1 - x^2 - y^2).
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
