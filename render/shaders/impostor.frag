// A string (a tube) or a knot (a sphere), shaded from its rebuilt normal,
// at the depth of its rebuilt surface: the quad lies through the centre, and
// the surface's nearer half is the radius (|e3|) nearer at the middle. So a
// knot at a frame joint stays inside the joint, and a string enters a bar
// where it meets it.
in vec3 v_world; in vec3 v_e1; in vec3 v_e2; in vec3 v_e3; in vec2 v_coord; in vec3 v_color; in vec4 v_light;
in float v_coverage;  // the share of the drawn width (area, a knot's) it covers
in float v_px;        // a pixel over the drawn radius
uniform mat4 u_view_proj;
uniform int u_analytic;  // 1: the net, single-sampled, its coverage as alpha; 0: the joints, under MSAA
uniform int u_single_sample;  // 1: the joints with no multisampling (--samples 1)
out vec4 color;
// Under MSAA (the frame's joints), alpha-to-coverage turns alpha into whole
// samples (4 of them), so a joint covering 0.1 of the drawn width would
// cover one sample or none everywhere; dithered by a quarter (dither.glsl),
// the samples covered average the share over neighbouring pixels.
//
// The net (u_analytic) is drawn after the resolve, single-sampled and
// blended: its alpha is the share of the pixel its edge covers (the
// distance to the silhouette over the pixel, from the quad's fringe) times
// its width's share (a string thinner than it is drawn). Past the
// silhouette the surface is the silhouette's.
void main() {
  float d = length(v_coord);  // a knot's distance from its centre, a string's from its axis
  float edge = u_analytic != 0 ? clamp((1.0 - d) / v_px + 0.5, 0.0, 1.0) : 1.0;
  if (u_analytic != 0 ? edge <= 0.0 : d > 1.0) discard;
  vec2 q = d > 1.0 ? v_coord / d : v_coord;
  float z = sqrt(max(1.0 - dot(q, q), 0.0));
  vec3 surface = v_world + v_e1 * (q.x - v_coord.x) + v_e2 * (q.y - v_coord.y) + v_e3 * z;
  vec4 clip = u_view_proj * vec4(surface, 1.0);
  gl_FragDepth = 0.5 + 0.5 * clip.z / clip.w;
  vec3 n = normalize(v_e1 * q.x + v_e2 * q.y + v_e3 * z);
  float alpha = 1.0;
  if (u_analytic != 0) {
    alpha = edge * v_coverage;
  } else if (v_coverage < 1.0) {
    // Single-sampled, the pixel itself is kept with the share's chance.
    if (u_single_sample != 0 && v_coverage < dither(gl_FragCoord.xy)) discard;
    // (Mesa's alpha-to-coverage covers ceil(4 alpha) samples: the dither
    // lowers alpha by up to a quarter so that the count averages 4 alpha.)
    alpha = clamp(v_coverage + (dither(gl_FragCoord.xy) - 1.0) * 0.25, 0.0, 1.0);
  }
  color = vec4(shade(v_color, n, surface, v_light, 24.0), alpha);
}
