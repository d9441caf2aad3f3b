#version 330 core
// Vertical gradient with a faint vignette.
in vec2 vUv;
uniform vec3 uTop;     // sRGB
uniform vec3 uBottom;  // sRGB
out vec4 fragColor;
void main() {
  vec3 c = mix(uBottom, uTop, smoothstep(0.0, 1.0, vUv.y));
  vec2 d = vUv - 0.5;
  c *= 1.0 - 0.25 * dot(d, d);
  fragColor = vec4(c, 1.0);
}
