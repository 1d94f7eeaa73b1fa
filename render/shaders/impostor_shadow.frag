// An impostor in the shadow map: the quad's corners outside its disc cast
// nothing, and one drawn wider than it is (thinner than a texel and a half)
// is kept on its share of the texels, by the 4 x 4 ordered dither (dither.glsl), so that the
// lookups' average over a pixel's texels is its width's share.
in vec2 v_coord;
in float v_coverage;
void main() {
  if (dot(v_coord, v_coord) > 1.0 || v_coverage < dither(gl_FragCoord.xy)) discard;
}
