// Clearance heat map, vertex stage: pass the floor point's world XY to the fragment stage.
#version 120
varying vec2 world_xy;
void main() {
  world_xy = gl_Vertex.xy;
  gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
