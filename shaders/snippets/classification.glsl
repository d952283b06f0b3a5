// Volume sampling and classification. The table (windowing, transfer function, colour
// adjustment, all functions of HU) is built on the CPU by core/reference/ClassificationLut and
// interpolated here by hand with texelFetch, so no filtering precision differs between GPUs.
#ifndef DIAPHANE_CLASSIFICATION_GLSL
#define DIAPHANE_CLASSIFICATION_GLSL

layout(binding = TEXTURE_VOLUME) uniform sampler3D uVolume;  // R32F holding HU
layout(binding = TEXTURE_CLASSIFICATION) uniform sampler1D uLut;  // RGBA32F, premultiplied
uniform mat4 uPatientToTexture; // patient -> [0, 1]^3 texture coordinates
uniform vec3 uTexelSize;        // 1 / dimensions
uniform float uLutFirstHu;
uniform float uLutSpacingHu;
uniform int uLutEntries;
uniform bool uLutClamps;        // maximum intensity: clamp to the window instead of clearing
uniform float uUnitDistanceMm;  // the table's slab thickness

float sampleHu(vec3 textureCoordinate) { return texture(uVolume, textureCoordinate).r; }

vec4 classify(float hu) {
  float position = (hu - uLutFirstHu) / uLutSpacingHu;
  float last = float(uLutEntries - 1);
  bool outside = !uLutClamps && (position < 0.0 || position > last);
  position = clamp(position, 0.0, last);
  int lower = min(int(position), uLutEntries - 2);
  vec4 value = mix(texelFetch(uLut, lower, 0), texelFetch(uLut, lower + 1, 0), position - float(lower));
  return outside ? vec4(0.0) : value;
}

// The HU gradient at a texture coordinate, central differences one texel apart, turned from
// index space into patient space by uIndexGradientToPatient (HU per mm).
uniform mat3 uIndexGradientToPatient;
vec3 patientGradient(vec3 tc) {
  vec3 g = vec3(sampleHu(tc + vec3(uTexelSize.x, 0, 0)) - sampleHu(tc - vec3(uTexelSize.x, 0, 0)),
                sampleHu(tc + vec3(0, uTexelSize.y, 0)) - sampleHu(tc - vec3(0, uTexelSize.y, 0)),
                sampleHu(tc + vec3(0, 0, uTexelSize.z)) - sampleHu(tc - vec3(0, 0, uTexelSize.z)));
  return uIndexGradientToPatient * (0.5 * g);
}

#endif
