// The w of a glTF primitive's TANGENT, which vtkGLTFDocumentLoader 9.1 to 9.3 drops (it
// keeps x, y and z): B = cross(N, T) w (glTF 2.0, 3.7.2.1), -1 where the texture
// coordinates are mirrored.
#ifndef LabGltfTangentSigns_h
#define LabGltfTangentSigns_h

#include <vtkGLTFDocumentLoader.h>
#include <vtkSmartPointer.h>

class vtkFloatArray;

namespace lablight
{
/// The primitive's bitangent signs (obj::bitangentSignName), one a point, read from its
/// TANGENT accessor's buffer (sparse values included): -1 where w is negative, else +1.
/// Null where it has no TANGENT, or one that is not VEC4 floats inside its buffer.
vtkSmartPointer<vtkFloatArray> gltfBitangentSigns(
  const vtkGLTFDocumentLoader::Model& model, const vtkGLTFDocumentLoader::Primitive& primitive);
}

#endif
