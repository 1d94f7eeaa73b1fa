// The shadow map: the meshes' depth from the sun.
layout(location = 0) in vec3 a_pos;
uniform mat4 u_model, u_light_view_proj;
void main() { gl_Position = u_light_view_proj * u_model * vec4(a_pos, 1.0); }
