#version 330 core
in vec4 vColor;
in float vSize;
uniform float uAlpha;
out vec4 fragColor;
vec3 toSrgb(vec3 c) { return pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2)); }
void main() {
  vec2 p = gl_PointCoord * 2.0 - 1.0;
  float r = length(p);
  float aa = 2.0 / max(vSize, 1.0);
  if (r > 1.0) discard;
  vec3 n = vec3(p.x, -p.y, sqrt(max(1.0 - r * r, 0.0)));
  vec3 l = normalize(vec3(-0.45, 0.6, 0.66));
  float diff = max(dot(n, l), 0.0);
  float spec = pow(max(dot(n, normalize(l + vec3(0, 0, 1))), 0.0), 32.0);
  vec3 c = vColor.rgb * (0.38 + 0.72 * diff) + vec3(0.35 * spec);
  // dark outline so discs read on any background
  float outline = smoothstep(1.0 - 2.5 * aa, 1.0 - 1.5 * aa, r);
  c = mix(c, vec3(0.02), outline * 0.85);
  float alpha = 1.0 - smoothstep(1.0 - aa, 1.0, r);
  fragColor = vec4(toSrgb(c), alpha * vColor.a * uAlpha);
}
