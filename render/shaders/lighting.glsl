// Lighting shared by every lit surface: a sun with a filtered shadow lookup,
// a sky fill from above, a faint ground bounce, a specular highlight, and
// distance fog towards the horizon colour. Textures are sRGB; light is
// computed linearly and tone-mapped back.
uniform vec3 u_light_dir;
uniform vec3 u_eye;
uniform vec3 u_horizon_linear;
uniform sampler2DShadow u_shadow;
uniform int u_one_tap;  // 1: a single lookup at the pixel's centre (strings and knots)
uniform int u_unshadowed;  // 1: the sun is seen everywhere, 2: nowhere (the cached backgrounds)
// How much of the sun a pixel sees: four bilinear lookups on a rotated grid
// across the pixel's footprint in the map (so a shadow's edge, or a shadow
// thinner than the pixel, covers its share of the pixel instead of
// stair-stepping or aliasing), each half a texel out from the middle (so
// edges are soft over a texel or two where the map is coarser than the
// pixel), at the receiver's own depth under each (its slope from the
// pixel's derivatives). A caster thinner than a texel and a half is in the
// map at that width on its share of the texels (impostor_shadow.frag), so
// the lookups average its shadow to its width.
float sun_visibility(vec4 lp, float ndl) {
  vec3 p = lp.xyz / lp.w * 0.5 + 0.5;
  vec3 dx = dFdx(p), dy = dFdy(p);  // before any branch: derivatives need the whole 2 x 2 block
  if (u_unshadowed == 1) return 1.0;
  if (u_unshadowed == 2) return 0.0;
  if (p.z > 1.0 || p.x < 0.0 || p.x > 1.0 || p.y < 0.0 || p.y > 1.0) return 1.0;
  float bias = 0.0008 + 0.0025 * (1.0 - ndl);
  if (u_one_tap != 0) return texture(u_shadow, vec3(p.xy, p.z - bias));
  vec2 t = 0.5 / vec2(textureSize(u_shadow, 0));
  const vec2 grid[4] = vec2[4](vec2(-0.375, -0.125), vec2(0.125, -0.375), vec2(0.375, 0.125), vec2(-0.125, 0.375));
  float lit = 0.0;
  for (int k = 0; k < 4; ++k) {
    vec3 q = p + grid[k].x * dx + grid[k].y * dy;
    lit += texture(u_shadow, vec3(q.xy + sign(grid[k]) * t, q.z - bias));
  }
  return 0.25 * lit;
}
// The light a surface sends back, before tone mapping, and its fog.
vec4 radiance_fog(vec3 albedo, vec3 n, vec3 world, vec4 lp, float shininess) {
  vec3 l = normalize(u_light_dir);
  float ndl = max(dot(n, l), 0.0);
  float vis = sun_visibility(lp, ndl);
  vec3 sun = vec3(1.0, 0.95, 0.88) * 2.4 * ndl * vis;
  vec3 fill = vec3(0.50, 0.62, 0.85) * 0.55 * (0.6 + 0.4 * n.y);
  vec3 bounce = vec3(0.30, 0.34, 0.24) * 0.25 * (0.5 - 0.5 * n.y);
  vec3 v = normalize(u_eye - world);
  vec3 h = normalize(l + v);
  float spec = shininess > 0.0 ? pow(max(dot(n, h), 0.0), shininess) * 0.35 * vis * step(0.0, dot(n, l)) : 0.0;
  vec3 c = albedo * (sun + fill + bounce) + vec3(spec);
  float fog = 1.0 - exp(-max(length(u_eye - world) - 25.0, 0.0) / 70.0);
  return vec4(c, fog);
}
// Tone map, fog, and the display encoding.
vec3 encode(vec4 c) {
  vec3 t = c.rgb / (c.rgb + vec3(0.85));  // Reinhard-style tone map
  t = mix(t, u_horizon_linear, c.a);
  // Encoded here, not by an sRGB framebuffer: llvmpipe's sRGB store path made
  // frames 30% slower (measured).
  return pow(t, vec3(1.0 / 2.2));
}
vec3 shade(vec3 albedo, vec3 n, vec3 world, vec4 lp, float shininess) {
  return encode(radiance_fog(albedo, n, world, lp, shininess));
}
