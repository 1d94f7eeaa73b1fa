// A 4 x 4 ordered dither in (0, 1) at a pixel (or texel): the same
// position gets the same value (determinism), and any 4 x 4 block holds
// each of the sixteen levels once, so keeping a fragment where a share
// exceeds it keeps that share of the block.
float dither(vec2 p) {
  const float m[16] = float[16](0.0, 8.0, 2.0, 10.0, 12.0, 4.0, 14.0, 6.0, 3.0, 11.0, 1.0, 9.0, 15.0, 7.0, 13.0, 5.0);
  ivec2 q = ivec2(p) & 3;
  return (m[q.x + 4 * q.y] + 0.5) / 16.0;
}
