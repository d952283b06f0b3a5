#include "io/mesh/AssimpMeshImporter.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "model/LoadError.h"

namespace diaphane {

namespace {

glm::dmat4 toGlm(const aiMatrix4x4& m) {
  // Assimp is row-major (a1..a4 is the first row); glm is column-major.
  return glm::dmat4(m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4,
                    m.b4, m.c4, m.d4);
}

struct MergeState {
  Mesh mesh;
  bool allHaveNormals = true;
};

void appendMesh(const aiMesh& source, const glm::dmat4& transform, MergeState& state) {
  const auto base = static_cast<std::uint32_t>(state.mesh.positions.size());
  const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(transform)));
  const bool mirrored = glm::determinant(glm::dmat3(transform)) < 0.0;
  state.allHaveNormals = state.allHaveNormals && source.HasNormals();
  for (unsigned v = 0; v < source.mNumVertices; ++v) {
    const aiVector3D& p = source.mVertices[v];
    state.mesh.positions.emplace_back(transform * glm::dvec4(p.x, p.y, p.z, 1.0));
    if (source.HasNormals()) {
      const aiVector3D& n = source.mNormals[v];
      state.mesh.normals.emplace_back(glm::normalize(normalMatrix * glm::dvec3(n.x, n.y, n.z)));
    }
  }
  for (unsigned f = 0; f < source.mNumFaces; ++f) {
    const aiFace& face = source.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines after aiProcess_Triangulate
    state.mesh.indices.push_back(base + face.mIndices[0]);
    state.mesh.indices.push_back(base + face.mIndices[mirrored ? 2 : 1]);
    state.mesh.indices.push_back(base + face.mIndices[mirrored ? 1 : 2]);
  }
}

void visit(const aiScene& scene, const aiNode& node, const glm::dmat4& parent, MergeState& state) {
  const glm::dmat4 transform = parent * toGlm(node.mTransformation);
  for (unsigned i = 0; i < node.mNumMeshes; ++i)
    appendMesh(*scene.mMeshes[node.mMeshes[i]], transform, state);
  for (unsigned i = 0; i < node.mNumChildren; ++i)
    visit(scene, *node.mChildren[i], transform, state);
}

}  // namespace

Mesh AssimpMeshImporter::import(const std::string& path) {
  Assimp::Importer importer;
  const unsigned flags =
      aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (scene == nullptr || scene->mRootNode == nullptr ||
      (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
    throw LoadError(
        Diagnostic::of<DiagnosticCode::Malformed>(path, {"reason", importer.GetErrorString()}));
  }
  MergeState state;
  visit(*scene, *scene->mRootNode, glm::dmat4(1.0), state);
  if (!state.allHaveNormals) state.mesh.normals.clear();
  return std::move(state.mesh);
}

}  // namespace diaphane
