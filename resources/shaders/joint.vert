#version 330 core
// Joints as screen-space discs (point sprites), shaded like small spheres. The disc's depth is pulled
// towards the camera by its own radius, so bones meeting at the joint do not cut into it.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec4 aColor;
layout(location = 2) in float aSize;  // diameter in logical pixels
uniform mat4 uView;
uniform mat4 uProjection;
uniform float uPixelRatio;    // device pixels per logical pixel
uniform float uWorldPerPixel; // world size of one logical pixel at unit view depth
out vec4 vColor;
out float vSize;
void main() {
  vColor = aColor;
  vSize = aSize * uPixelRatio;
  gl_PointSize = vSize;
  vec4 pv = uView * vec4(aPosition, 1.0);
  float radius = 0.5 * aSize * uWorldPerPixel * max(-pv.z, 0.0);
  vec4 front = uProjection * vec4(pv.xyz + normalize(-pv.xyz) * radius, 1.0);
  vec4 centre = uProjection * pv;
  gl_Position = vec4(centre.xy, front.z / front.w * centre.w, centre.w);
}
