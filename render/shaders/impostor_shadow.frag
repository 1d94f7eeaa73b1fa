// An impostor in the shadow map: the quad's corners outside its disc cast
// nothing, and one drawn wider than it is (thinner than a texel and a half)
// is kept on its share of the texels, by a 4 x 4 ordered dither, so that the
// lookups' average over a pixel's texels is its width's share.
in vec2 v_coord;
in float v_coverage;
float dither(vec2 p) {
  const float m[16] = float[16](0.0, 8.0, 2.0, 10.0, 12.0, 4.0, 14.0, 6.0, 3.0, 11.0, 1.0, 9.0, 15.0, 7.0, 13.0, 5.0);
  ivec2 q = ivec2(p) & 3;
  return (m[q.x + 4 * q.y] + 0.5) / 16.0;
}
void main() {
  if (dot(v_coord, v_coord) > 1.0 || v_coverage < dither(gl_FragCoord.xy)) discard;
}
