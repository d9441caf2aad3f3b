#version 330 core
// Two-sided studio lighting in view space: a warm key light from the upper left, a cool fill from the
// right, a rim light from behind and a sky/ground hemisphere ambient. Lighting is done in linear space and
// written gamma-encoded.
in vec3 vPositionView;
in vec3 vNormalView;
in vec4 vColor;

uniform vec4 uColor;      // base colour (linear rgb) and opacity
uniform vec3 uUpView;     // world up in view space (hemisphere ambient)
uniform float uSpecular;  // specular strength
uniform float uLit;       // 1: lit, 0: flat uColor (wireframe)

out vec4 fragColor;

vec3 toSrgb(vec3 c) { return pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2)); }

void main() {
  vec4 base = uColor * vColor;
  if (uLit < 0.5) {
    fragColor = vec4(toSrgb(base.rgb), base.a);
    return;
  }
  vec3 n = normalize(vNormalView);
  vec3 v = normalize(-vPositionView);
  if (dot(n, v) < 0.0) n = -n;  // two-sided: back faces and inconsistently oriented meshes light alike

  vec3 keyDir = normalize(vec3(-0.45, 0.65, 0.62));
  vec3 fillDir = normalize(vec3(0.7, 0.1, 0.7));
  vec3 rimDir = normalize(vec3(0.1, 0.35, -0.93));
  vec3 keyCol = vec3(1.00, 0.95, 0.88) * 1.05;
  vec3 fillCol = vec3(0.70, 0.80, 1.00) * 0.22;
  vec3 rimCol = vec3(1.0) * 0.35;

  float hemi = 0.5 + 0.5 * dot(n, normalize(uUpView));
  vec3 ambient = mix(vec3(0.10, 0.09, 0.08), vec3(0.30, 0.33, 0.38), hemi);

  float nk = max(dot(n, keyDir), 0.0);
  float nf = max(dot(n, fillDir), 0.0);
  float rim = pow(1.0 - max(dot(n, v), 0.0), 3.0) * max(dot(n, rimDir) + 0.6, 0.0);

  vec3 h = normalize(keyDir + v);
  float spec = pow(max(dot(n, h), 0.0), 48.0) * uSpecular * (nk > 0.0 ? 1.0 : 0.0);

  vec3 c = base.rgb * (ambient + keyCol * nk + fillCol * nf) + rimCol * rim * 0.5 + vec3(spec);
  fragColor = vec4(toSrgb(c), base.a);
}
