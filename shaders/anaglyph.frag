// Red-cyan anaglyph of a stereo pair (StereoCompositor): red from the left eye's frame, green
// and blue from the right eye's, each channel taken unchanged, so that it is exactly that eye's
// mono frame.
layout(binding = TEXTURE_LEFT_EYE) uniform sampler2D uLeft;
layout(binding = TEXTURE_RIGHT_EYE) uniform sampler2D uRight;
out vec4 outColor;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  outColor = vec4(texelFetch(uLeft, pixel, 0).r, texelFetch(uRight, pixel, 0).gb, 1.0);
}
