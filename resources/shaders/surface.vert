#version 330 core
// Lit surfaces: the animal mesh and the bone octahedra. World = model space (identity model matrix).
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColor;  // per-vertex colour (bones); the mesh leaves the array off (white)

uniform mat4 uView;
uniform mat4 uProjection;

out vec3 vPositionView;
out vec3 vNormalView;
out vec4 vColor;

void main() {
  vec4 p = uView * vec4(aPosition, 1.0);
  vPositionView = p.xyz;
  vNormalView = mat3(uView) * aNormal;
  vColor = aColor;
  gl_Position = uProjection * p;
}
