// A string (a tube) or a knot (a sphere), shaded from its rebuilt normal,
// at the depth of its rebuilt surface: the quad lies through the centre, and
// the surface's nearer half is the radius (|e3|) nearer at the middle. So a
// knot at a frame joint stays inside the joint, and a string enters a bar
// where it meets it.
in vec3 v_world; in vec3 v_e1; in vec3 v_e2; in vec3 v_e3; in vec2 v_coord; in vec3 v_color; in vec4 v_light;
in float v_coverage;  // the share of the drawn quad's width (area, a knot's) it covers
uniform mat4 u_view_proj;
uniform int u_single_sample;  // 1: no multisampling (--samples 1)
out vec4 color;
// Alpha-to-coverage turns alpha into whole samples (4 of them), so a string
// covering 0.1 of the drawn width would cover one sample or none
// everywhere; dithered by a quarter (dither.glsl), the samples covered
// average the share over neighbouring pixels.
void main() {
  float r2 = dot(v_coord, v_coord);
  if (r2 > 1.0) discard;
  float z = sqrt(1.0 - r2);
  vec3 surface = v_world + v_e3 * z;
  vec4 clip = u_view_proj * vec4(surface, 1.0);
  gl_FragDepth = 0.5 + 0.5 * clip.z / clip.w;
  vec3 n = normalize(v_e1 * v_coord.x + v_e2 * v_coord.y + v_e3 * z);
  // (Mesa's alpha-to-coverage covers ceil(4 alpha) samples: the dither
  // lowers alpha by up to a quarter so that the count averages 4 alpha.)
  // Single-sampled, the pixel itself is kept with the share's chance.
  float alpha = 1.0;
  if (v_coverage < 1.0) {
    if (u_single_sample != 0 && v_coverage < dither(gl_FragCoord.xy)) discard;
    alpha = clamp(v_coverage + (dither(gl_FragCoord.xy) - 1.0) * 0.25, 0.0, 1.0);
  }
  color = vec4(shade(v_color, n, surface, v_light, 24.0), alpha);
}
