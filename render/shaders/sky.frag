// The sky's gradient from the horizon up, and the sun's disc.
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
