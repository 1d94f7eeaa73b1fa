// The shadow map: an impostor's corners outside its disc cast nothing.
in vec2 v_coord;
void main() { if (dot(v_coord, v_coord) > 1.0) discard; }
