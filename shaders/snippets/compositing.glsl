// Front-to-back compositing of premultiplied RGBA, the jitter hash and the 8-bit early-stop
// test. CPU twin: core/reference/Compositing.cpp.
#ifndef DIAPHANE_COMPOSITING_GLSL
#define DIAPHANE_COMPOSITING_GLSL

// a' = 1 - (1 - a)^(length / unit), colour scaled alike so it stays premultiplied.
vec4 correctOpacity(vec4 premultiplied, float lengthMm, float unitDistanceMm) {
  float alpha = premultiplied.a;
  vec4 result = premultiplied;
  if (alpha <= 0.0) {
    result = vec4(0.0);
  } else if (alpha < 1.0) {
    float corrected = 1.0 - pow(1.0 - alpha, lengthMm / unitDistanceMm);
    result = premultiplied * (corrected / alpha);
  }
  return result;
}

void over(inout vec4 accumulated, vec4 premultiplied) {
  accumulated += (1.0 - accumulated.a) * premultiplied;
}

float toByte(float value) { return floor(clamp(value, 0.0, 1.0) * 255.0 + 0.5); }

// Whatever lies behind adds at most (1 - A) to each channel.
bool restCannotChange8Bit(vec4 accumulated) {
  float rest = 1.0 - accumulated.a;
  vec3 now = vec3(toByte(accumulated.r), toByte(accumulated.g), toByte(accumulated.b));
  vec3 most = vec3(toByte(accumulated.r + rest), toByte(accumulated.g + rest),
                   toByte(accumulated.b + rest));
  return all(equal(now, most));
}

uint pcgHash(uint value) {
  uint state = value * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

// In [0, 1) steps; exact in float (24 bits).
float jitterOffset(uint x, uint y, uint seed) {
  uint hash = pcgHash(x + pcgHash(y + pcgHash(seed)));
  return float(hash >> 8u) * (1.0 / 16777216.0);
}

#endif
