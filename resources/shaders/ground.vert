#version 330 core
// The ground: one quad in the plane under the model; the grid is drawn procedurally in ground.frag.
layout(location = 0) in vec3 aPosition;
uniform mat4 uView;
uniform mat4 uProjection;
out vec3 vWorld;
void main() {
  vWorld = aPosition;
  gl_Position = uProjection * uView * vec4(aPosition, 1.0);
}
