#version 330 core
// Lit surfaces: the animal mesh and the bone octahedra. World = model space (identity model matrix).
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColor;  // per-vertex colour (bones); the mesh leaves the array off (white)
layout(location = 3) in float aWeight;  // heat map: the selected bone's skin weight of this vertex, in [0, 1]

uniform mat4 uView;
uniform mat4 uProjection;
uniform float uHeat;  // 1: colour by aWeight (heat map of the selected bone), 0: aColor

out vec3 vPositionView;
out vec3 vNormalView;
out vec4 vColor;

// Weight ramp: 0 deep blue, 0.25 cyan, 0.5 green, 0.75 yellow, 1 red (linear rgb).
vec3 heat(float w) {
  w = clamp(w, 0.0, 1.0);
  vec3 c0 = vec3(0.02, 0.05, 0.45), c1 = vec3(0.0, 0.55, 0.9), c2 = vec3(0.1, 0.75, 0.2), c3 = vec3(0.95, 0.85, 0.05),
       c4 = vec3(0.9, 0.08, 0.03);
  if (w < 0.25) return mix(c0, c1, w / 0.25);
  if (w < 0.5) return mix(c1, c2, (w - 0.25) / 0.25);
  if (w < 0.75) return mix(c2, c3, (w - 0.5) / 0.25);
  return mix(c3, c4, (w - 0.75) / 0.25);
}

void main() {
  vec4 p = uView * vec4(aPosition, 1.0);
  vPositionView = p.xyz;
  vNormalView = mat3(uView) * aNormal;
  vColor = uHeat > 0.5 ? vec4(heat(aWeight), 1.0) : aColor;
  gl_Position = uProjection * p;
}
