// The shadow map's coverage for an impostor: the share of the texel the
// string or knot covers (1 when it is a texel and a half wide or more); the
// quad's corners outside its disc cast nothing.
in vec2 v_coord;
in float v_coverage;
out vec4 coverage;
void main() {
  if (dot(v_coord, v_coord) > 1.0) discard;
  coverage = vec4(v_coverage);
}
