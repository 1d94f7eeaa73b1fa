// A lit mesh: tint times texture, shaded by lighting.glsl; or, for the
// ground's caches, the light itself before tone mapping.
in vec3 v_world; in vec3 v_normal; in vec2 v_uv; in vec4 v_light;
uniform sampler2D u_texture;
uniform int u_textured;
uniform vec3 u_tint_linear;
uniform float u_shininess;
uniform int u_linear_out;
out vec4 color;
void main() {
  // sRGB textures: the sampler returns linear values.
  vec3 albedo = u_tint_linear;
  if (u_textured != 0) albedo *= texture(u_texture, v_uv).rgb;
  vec4 rf = radiance_fog(albedo, normalize(v_normal), v_world, v_light, u_shininess);
  // 1: the light itself, for the ground's caches (float textures).
  color = u_linear_out != 0 ? rf : vec4(encode(rf), 1.0);
}
