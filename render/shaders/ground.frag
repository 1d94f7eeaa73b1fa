// The shadowed ground, cheaply: the light the ground sends back in full sun
// and in full shadow is cached per camera (with its fog); a pixel mixes the
// two by how much of the sun it sees, which is exactly how the sun's term
// enters, then tone-maps and encodes as every surface does.
in vec3 v_world; in vec3 v_normal; in vec2 v_uv; in vec4 v_light;
uniform sampler2D u_lit, u_dark;
out vec4 color;
void main() {
  float vis = sun_visibility(v_light, max(dot(normalize(v_normal), normalize(u_light_dir)), 0.0));
  ivec2 at = ivec2(gl_FragCoord.xy);
  vec4 lit = texelFetch(u_lit, at, 0), dark = texelFetch(u_dark, at, 0);
  if (lit.a < 0.0) discard;  // no ground at this pixel's centre: the background's edge stands
  color = vec4(encode(vec4(dark.rgb + vis * (lit.rgb - dark.rgb), lit.a)), 1.0);
}
