#pragma once
// Every binding point and unit that the C++ side and the GLSL share, in one place. ShaderSource
// prepends each as a `#define` (the name below) to every program, so a shader writes
// `layout(binding = IMAGE_HEADS)` and the renderer binds `ShaderBindings::kHeadsImage`: the two
// cannot drift apart.
#include <QOpenGLFunctions_4_5_Core>
#include <array>

namespace diaphane::render {

struct ShaderBinding {
  const char* define;
  GLuint point;
};

namespace ShaderBindings {

// Shader storage buffers.
inline constexpr GLuint kNodeCounterBuffer = 0;     // the list pass's node counter
inline constexpr GLuint kFirstNodeChunkBuffer = 1;  // node storage, chunks 0..3 at 1..4
inline constexpr GLuint kNodeChunkBuffers = 4;
inline constexpr GLuint kListStatisticsBuffer = 5;  // the resolve's list figures
// Image units.
inline constexpr GLuint kHeadsImage = 0;     // r32ui list heads
inline constexpr GLuint kCountsImage = 1;    // r32ui fragments per pixel (depth complexity)
inline constexpr GLuint kOutputImage = 2;    // rgba8 resolve output
inline constexpr GLuint kSurfacesImage = 3;  // rg32ui nearest opaque fragment
// Texture units.
inline constexpr GLuint kVolumeTexture = 0;
inline constexpr GLuint kClassificationTexture = 1;
inline constexpr GLuint kBrickTexture = 2;
inline constexpr GLuint kPreintegrationTexture = 3;
inline constexpr GLuint kLeftEyeTexture = 0;  // the anaglyph's two eye frames
inline constexpr GLuint kRightEyeTexture = 1;

inline constexpr std::array<ShaderBinding, 16> kDefines{{
    {"SSBO_NODE_COUNTER", kNodeCounterBuffer},
    {"SSBO_NODE_CHUNK_0", kFirstNodeChunkBuffer},
    {"SSBO_NODE_CHUNK_1", kFirstNodeChunkBuffer + 1},
    {"SSBO_NODE_CHUNK_2", kFirstNodeChunkBuffer + 2},
    {"SSBO_NODE_CHUNK_3", kFirstNodeChunkBuffer + 3},
    {"SSBO_LIST_STATISTICS", kListStatisticsBuffer},
    {"IMAGE_HEADS", kHeadsImage},
    {"IMAGE_COUNTS", kCountsImage},
    {"IMAGE_OUTPUT", kOutputImage},
    {"IMAGE_SURFACES", kSurfacesImage},
    {"TEXTURE_VOLUME", kVolumeTexture},
    {"TEXTURE_CLASSIFICATION", kClassificationTexture},
    {"TEXTURE_BRICKS", kBrickTexture},
    {"TEXTURE_PREINTEGRATION", kPreintegrationTexture},
    {"TEXTURE_LEFT_EYE", kLeftEyeTexture},
    {"TEXTURE_RIGHT_EYE", kRightEyeTexture},
}};

}  // namespace ShaderBindings
}  // namespace diaphane::render
