// An impostor's attributes and how wide it is drawn, shared by the scene's
// impostors and their shadows: a quad per string or knot, its corner at
// a_pos, e1 (and e2, a knot's) the radius long across it, e3 towards the
// viewer (or the sun), a_coord the corner's place in the quad.
//
// Thin ones stay clean at every size: a string or knot narrower than a
// pixel and a half (a texel and a half, in the shadow map) is drawn that
// wide and covers only its share (its width's share for a string, its
// area's for a knot), so it fades instead of aliasing or vanishing; and a
// net's knot shrinks towards the strings' radius while they are under four
// pixels wide, and goes under one and a half, so that at small sizes the
// knots do not dot the picture.
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_e1;
layout(location = 2) in vec3 a_e2;
layout(location = 3) in vec3 a_e3;
layout(location = 4) in vec2 a_coord;
layout(location = 5) in vec3 a_color;
layout(location = 6) in float a_shrink_to;
uniform mat4 u_view_proj;     // the camera's
uniform float u_pixel_per_w;  // a pixel's size in the world at the camera's clip w, over w
struct Sized {
  vec3 pos;        // the drawn corner
  float scale;     // drawn radius over the radius
  float coverage;  // the share of the drawn width (area, a knot's) it covers
  float extent;    // the quad's half-size over the drawn radius (1 but for a fringe)
  float px;        // a pixel (or texel) over the drawn radius
  bool culled;     // not drawn at all
};
// Sized for a target whose pixel is `per_w` times the clip w of `proj` (the
// camera's pixel for the frame; the sun's texel, w = 1, for the shadow map),
// the quad `fringe` pixels wider all round than the drawn surface (for the
// coverage of its edge, impostor.frag). A knot shrinks by the camera's pixel
// in both, so that its shadow is the shadow of the knot drawn.
Sized size_impostor(mat4 proj, float per_w, float fringe) {
  vec3 centre = a_pos - a_e1 * a_coord.x - a_e2 * a_coord.y;
  float r = length(a_e1);
  float seen = (u_view_proj * vec4(centre, 1.0)).w * u_pixel_per_w;
  float pixel = (proj * vec4(centre, 1.0)).w * per_w;
  bool knot = dot(a_e2, a_e2) > 0.0;
  float drawn = r;
  if (a_shrink_to > 0.0) drawn = mix(min(r, a_shrink_to), r, smoothstep(1.5, 4.0, 2.0 * a_shrink_to / seen));
  float least = 0.75 * pixel;
  float cover = drawn < least ? drawn / least : 1.0;
  drawn = max(drawn, least);
  Sized s;
  // A net's knot shrunk all the way (strings under a pixel and a half) would
  // only ink the strings' crossing again: it is not drawn.
  s.culled = a_shrink_to > 0.0 && 2.0 * a_shrink_to / seen < 1.5;
  s.scale = drawn / r;
  s.extent = (drawn + fringe * pixel) / drawn;
  s.px = pixel / drawn;
  s.pos = centre + (a_pos - centre) * (s.scale * s.extent);
  s.coverage = knot ? cover * cover : cover;
  return s;
}
