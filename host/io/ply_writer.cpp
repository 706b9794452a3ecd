// ply_writer.cpp — see ply_writer.h.
#include "io/ply_writer.h"

#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>

#include "core/error.h"

namespace vkray {

std::string ply_mesh_bytes(const Mesh& mesh, const std::filesystem::path& path) {
  // a one-mesh aiScene; its destructor frees what is allocated here
  aiScene scene;
  scene.mRootNode = new aiNode();
  scene.mRootNode->mNumMeshes = 1;
  scene.mRootNode->mMeshes = new unsigned[1]{0};
  scene.mNumMaterials = 1;
  scene.mMaterials = new aiMaterial*[1]{new aiMaterial()};
  scene.mNumMeshes = 1;
  scene.mMeshes = new aiMesh*[1]{new aiMesh()};
  aiMesh& out = *scene.mMeshes[0];
  out.mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  out.mMaterialIndex = 0;

  const unsigned n = unsigned(mesh.positions.size());
  out.mNumVertices = n;
  out.mVertices = new aiVector3D[n];
  for (unsigned v = 0; v < n; ++v)
    out.mVertices[v] = aiVector3D(mesh.positions[v].x, mesh.positions[v].y, mesh.positions[v].z);
  if (!mesh.normals.empty()) {
    out.mNormals = new aiVector3D[n];
    for (unsigned v = 0; v < n; ++v)
      out.mNormals[v] = aiVector3D(mesh.normals[v].x, mesh.normals[v].y, mesh.normals[v].z);
  }
  if (!mesh.uvs.empty()) {
    out.mTextureCoords[0] = new aiVector3D[n];
    out.mNumUVComponents[0] = 2;
    for (unsigned v = 0; v < n; ++v)
      out.mTextureCoords[0][v] = aiVector3D(mesh.uvs[v].x, mesh.uvs[v].y, 0);
  }
  out.mNumFaces = unsigned(mesh.triangles.size());
  out.mFaces = new aiFace[out.mNumFaces];
  for (unsigned f = 0; f < out.mNumFaces; ++f) {
    aiFace& face = out.mFaces[f];
    face.mNumIndices = 3;
    face.mIndices = new unsigned[3]{mesh.triangles[f].x, mesh.triangles[f].y, mesh.triangles[f].z};
  }

  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(&scene, "plyb");
  if (blob == nullptr)
    throw RuntimeError("cannot write mesh file '" + path.string() + "': " +
                       exporter.GetErrorString());
  if (blob->next != nullptr)
    throw RuntimeError("cannot write mesh file '" + path.string() +
                       "': assimp's PLY exporter made more than one file");
  return std::string(static_cast<const char*>(blob->data), blob->size);
}

} // namespace vkray
