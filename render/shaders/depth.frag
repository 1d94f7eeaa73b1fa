// The shadow map: the meshes' depth alone.
void main() {}
