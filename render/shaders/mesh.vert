// Meshes (balls, the frame, the ground): world position, normal, texture
// coordinates and the position in the sun's shadow map.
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
