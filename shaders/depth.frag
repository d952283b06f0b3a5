// Opaque depth pre-pass: fills the depth buffer so that fragments behind opaque surfaces are
// rejected before the list pass stores them. Writes no colour.
#include "roi.glsl"
in vec3 vPatient;
in vec3 vNormal;
uniform bool uClipMeshes;

void main() {
  if (uClipMeshes && !insideRoi(vPatient)) discard;
}
