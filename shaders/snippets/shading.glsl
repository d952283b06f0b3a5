// Two-sided Blinn-Phong with a headlight (the half vector is the view vector). CPU twin:
// core/reference/SurfaceShading.cpp; the constants must match.
#ifndef DIAPHANE_SHADING_GLSL
#define DIAPHANE_SHADING_GLSL

const float kAmbient = 0.3;
const float kDiffuse = 0.7;
const float kSpecular = 0.25;
const float kShininess = 24.0;

vec4 shadePremultiplied(vec4 classified, vec3 normal, vec3 toEye) {
  float len = length(normal);
  float cosine = abs(dot(normal / max(len, 1e-30), toEye));
  float specular = kSpecular * pow(cosine, kShininess);
  vec3 rgb = classified.rgb * (kAmbient + kDiffuse * cosine) + specular * classified.a;
  vec4 shaded = vec4(clamp(rgb, vec3(0.0), vec3(classified.a)), classified.a);
  return len > 1e-12 ? shaded : classified;
}

vec4 shadeSurface(vec3 color, float opacity, vec3 normal, vec3 toEye) {
  return shadePremultiplied(vec4(color * opacity, opacity), normal, toEye);
}

#endif
