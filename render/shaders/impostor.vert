// Impostors: a quad per string or knot; the fragment rebuilds the normal of a
// tube (coord.y = 0) or a sphere from the quad's frame: n = e1 x + e2 y + e3 sqrt(1 - x^2 - y^2),
// each e the radius long.
//
// Thin ones stay clean at every size: a string or knot narrower than a pixel
// and a half is drawn that wide and covers only its share (v_coverage, its
// width's share for a string, its area's for a knot; the fragment's alpha,
// turned into a sample mask by alpha-to-coverage), so it fades instead of
// aliasing or vanishing; and a net's knot shrinks towards the strings'
// radius while they are under four pixels wide, so that at small sizes
// the knots do not dot the picture.
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_e1;
layout(location = 2) in vec3 a_e2;
layout(location = 3) in vec3 a_e3;
layout(location = 4) in vec2 a_coord;
layout(location = 5) in vec3 a_color;
layout(location = 6) in float a_shrink_to;
uniform mat4 u_view_proj, u_light_view_proj;
uniform float u_pixel_per_w;  // a pixel's size in the world at eye depth w, over w
out vec3 v_world; out vec3 v_e1; out vec3 v_e2; out vec3 v_e3; out vec2 v_coord; out vec3 v_color; out vec4 v_light;
out float v_coverage;
void main() {
  vec3 centre = a_pos - a_e1 * a_coord.x - a_e2 * a_coord.y;
  float r = length(a_e1);
  float pixel = (u_view_proj * vec4(centre, 1.0)).w * u_pixel_per_w;
  bool knot = dot(a_e2, a_e2) > 0.0;
  float drawn = r;
  if (a_shrink_to > 0.0) drawn = mix(min(r, a_shrink_to), r, smoothstep(1.5, 4.0, 2.0 * a_shrink_to / pixel));
  float least = 0.75 * pixel;
  float cover = drawn < least ? drawn / least : 1.0;
  drawn = max(drawn, least);
  v_coverage = knot ? cover * cover : cover;
  vec3 pos = centre + (a_pos - centre) * (drawn / r);
  v_world = pos; v_e1 = a_e1 * (drawn / r); v_e2 = a_e2 * (drawn / r); v_e3 = a_e3 * (drawn / r);
  v_coord = a_coord; v_color = a_color;
  v_light = u_light_view_proj * vec4(pos, 1.0);
  gl_Position = u_view_proj * vec4(pos, 1.0);
}
