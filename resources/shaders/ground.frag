#version 330 core
// Anti-aliased grid (minor lines, major lines every 5), the two world axes in red and green/blue, a soft
// contact shadow under the model, and a fade towards the edge.
in vec3 vWorld;
uniform int uUpAxis;       // 2: ground is the XY plane (±Z up), 1: the XZ plane (±Y up), 0: the YZ plane (±X up)
uniform float uSpacing;    // minor line spacing (world units)
uniform vec2 uCenter;      // model centre on the ground plane
uniform float uExtent;     // fade radius
uniform vec2 uShadowRadius;  // model footprint half-extents on the ground
uniform float uShadow;     // shadow strength (0 when the surface is hidden)
out vec4 fragColor;

float gridLine(vec2 c, float widthPx) {
  vec2 g = abs(fract(c - 0.5) - 0.5) / max(fwidth(c), vec2(1e-6));
  return 1.0 - clamp(min(g.x, g.y) / widthPx, 0.0, 1.0);
}

void main() {
  vec2 q = uUpAxis == 2 ? vWorld.xy : uUpAxis == 1 ? vWorld.xz : vWorld.yz;
  float fade = 1.0 - smoothstep(0.45 * uExtent, uExtent, length(q - uCenter));
  float minor = gridLine(q / uSpacing, 1.0);
  float major = gridLine(q / (5.0 * uSpacing), 1.3);

  vec3 col = vec3(0.50, 0.53, 0.58);
  float a = max(minor * 0.16, major * 0.34);

  // world axes through the origin
  vec2 w = fwidth(q);
  float ax = 1.0 - clamp(abs(q.y) / (1.5 * w.y), 0.0, 1.0);  // the plane's first axis (X; Y when X is up)
  float ay = 1.0 - clamp(abs(q.x) / (1.5 * w.x), 0.0, 1.0);  // its second axis (Y when Z is up, else Z)
  vec3 red = vec3(0.85, 0.30, 0.30), green = vec3(0.45, 0.78, 0.35), blue = vec3(0.35, 0.55, 0.95);
  vec3 xCol = uUpAxis == 0 ? green : red;
  vec3 oCol = uUpAxis == 2 ? green : blue;
  if (ax > 0.0) { col = mix(col, xCol, ax); a = max(a, ax * 0.8); }
  if (ay > 0.0) { col = mix(col, oCol, ay); a = max(a, ay * 0.8); }

  // contact shadow: a soft ellipse under the model
  vec2 d = (q - uCenter) / max(uShadowRadius, vec2(1e-6));
  float s = uShadow * exp(-2.2 * dot(d, d));
  vec4 line = vec4(pow(col, vec3(1.0 / 2.2)), a * fade);
  vec4 shadow = vec4(0.0, 0.0, 0.0, s * 0.7);
  // composite the line over the shadow
  float outA = line.a + shadow.a * (1.0 - line.a);
  vec3 outC = outA > 0.0 ? (line.rgb * line.a + shadow.rgb * shadow.a * (1.0 - line.a)) / outA : vec3(0.0);
  if (outA < 0.004) discard;
  fragColor = vec4(outC, outA);
}
