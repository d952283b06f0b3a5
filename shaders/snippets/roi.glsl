// The region of interest: a box or an ellipsoid, tested in its unit frame. CPU twin:
// core/reference/RayClipper.cpp.
#ifndef DIAPHANE_ROI_GLSL
#define DIAPHANE_ROI_GLSL
#include "ray.glsl"

uniform bool uRoiEnabled;
uniform bool uRoiIsSphere;
uniform mat4 uPatientToRoi;

bool insideRoi(vec3 patient) {
  vec3 unit = (uPatientToRoi * vec4(patient, 1.0)).xyz;
  bool inside = uRoiIsSphere ? dot(unit, unit) <= 1.0 : all(lessThanEqual(abs(unit), vec3(1.0)));
  return !uRoiEnabled || inside;
}

vec2 intersectUnitBall(vec3 origin, vec3 direction) {
  float a = dot(direction, direction);
  float b = dot(origin, direction);
  float c = dot(origin, origin) - 1.0;
  float discriminant = b * b - a * c;
  float root = sqrt(max(discriminant, 0.0));
  return discriminant > 0.0 ? vec2((-b - root) / a, (-b + root) / a) : vec2(1.0, -1.0);
}

vec2 intersectRoi(Ray ray) {
  vec3 origin = (uPatientToRoi * vec4(ray.origin, 1.0)).xyz;
  vec3 direction = (uPatientToRoi * vec4(ray.direction, 0.0)).xyz;
  vec2 inside = uRoiIsSphere ? intersectUnitBall(origin, direction)
                             : intersectBox(origin, direction, vec3(-1.0), vec3(1.0));
  return uRoiEnabled ? inside : vec2(-1e30, 1e30);
}

#endif
