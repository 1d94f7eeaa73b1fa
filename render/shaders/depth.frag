// The shadow map: a mesh covers the whole of each texel it is drawn in.
out vec4 coverage;
void main() { coverage = vec4(1.0); }
