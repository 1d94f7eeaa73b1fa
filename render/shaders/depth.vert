// The shadow map: the casters' depth from the sun (meshes, and the
// impostors' quads).
layout(location = 0) in vec3 a_pos;
layout(location = 4) in vec2 a_coord;
uniform mat4 u_model, u_light_view_proj;
out vec2 v_coord;
void main() { v_coord = a_coord; gl_Position = u_light_view_proj * u_model * vec4(a_pos, 1.0); }
