// Meshes in patient space, for the opaque depth pre-pass and the fragment-list pass. The same
// source (and `invariant`) for both, so an opaque surface passes its own depth test (LEQUAL).
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 uViewProjection;
out vec3 vPatient;
out vec3 vNormal;
invariant gl_Position;

void main() {
  vPatient = aPosition;
  vNormal = aNormal;
  gl_Position = uViewProjection * vec4(aPosition, 1.0);
}
