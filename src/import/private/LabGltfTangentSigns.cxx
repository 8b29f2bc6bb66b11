#include "LabGltfTangentSigns.h"

#include "LabTangents.h"

#include <vtkFloatArray.h>

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace lablight
{
namespace
{
using Loader = vtkGLTFDocumentLoader;

// The bytes of a buffer view from `offset` on, if `size` of them lie inside its buffer.
const char* viewBytes(const Loader::Model& model, int view, size_t offset, size_t size)
{
  if (view < 0 || view >= int(model.BufferViews.size()))
  {
    return nullptr;
  }
  const Loader::BufferView& v = model.BufferViews[view];
  if (v.Buffer < 0 || v.Buffer >= int(model.Buffers.size()) || v.ByteOffset < 0 || v.ByteLength < 0 ||
    offset + size > size_t(v.ByteLength) || size_t(v.ByteOffset) + size_t(v.ByteLength) > model.Buffers[v.Buffer].size())
  {
    return nullptr;
  }
  return model.Buffers[v.Buffer].data() + v.ByteOffset + offset;
}

float readFloat(const char* at)
{
  float value;
  std::memcpy(&value, at, sizeof value);
  return value;
}

// A sparse accessor's index, of the component type given (unsigned byte, short or int).
bool readIndex(const char* at, Loader::ComponentType type, size_t& index)
{
  switch (type)
  {
    case Loader::ComponentType::UNSIGNED_BYTE:
      index = std::uint8_t(*at);
      return true;
    case Loader::ComponentType::UNSIGNED_SHORT:
    {
      std::uint16_t i;
      std::memcpy(&i, at, sizeof i);
      index = i;
      return true;
    }
    case Loader::ComponentType::UNSIGNED_INT:
    {
      std::uint32_t i;
      std::memcpy(&i, at, sizeof i);
      index = i;
      return true;
    }
    default:
      return false;
  }
}

size_t indexSize(Loader::ComponentType type)
{
  return type == Loader::ComponentType::UNSIGNED_BYTE ? 1 : type == Loader::ComponentType::UNSIGNED_SHORT ? 2 : 4;
}
}

vtkSmartPointer<vtkFloatArray> gltfBitangentSigns(const Loader::Model& model, const Loader::Primitive& primitive)
{
  const auto found = primitive.AttributeIndices.find("TANGENT");
  if (found == primitive.AttributeIndices.end() || found->second < 0 || found->second >= int(model.Accessors.size()))
  {
    return nullptr;
  }
  const Loader::Accessor& accessor = model.Accessors[found->second];
  if (accessor.ComponentTypeValue != Loader::ComponentType::FLOAT || accessor.NumberOfComponents != 4 ||
    accessor.Count <= 0)
  {
    return nullptr;
  }
  const size_t count = size_t(accessor.Count);
  auto signs = vtkSmartPointer<vtkFloatArray>::New();
  signs->SetName(obj::bitangentSignName);
  signs->SetNumberOfTuples(vtkIdType(count));
  signs->FillValue(1.0f); // a sparse accessor without a buffer view starts from zeros
  if (accessor.BufferView >= 0)
  {
    if (accessor.BufferView >= int(model.BufferViews.size()))
    {
      return nullptr;
    }
    const int stride = model.BufferViews[accessor.BufferView].ByteStride;
    const size_t step = stride > 0 ? size_t(stride) : 16;
    const char* bytes = viewBytes(model, accessor.BufferView, size_t(std::max(0, accessor.ByteOffset)),
      (count - 1) * step + 16);
    if (!bytes)
    {
      return nullptr;
    }
    for (size_t i = 0; i < count; ++i)
    {
      signs->SetValue(vtkIdType(i), readFloat(bytes + i * step + 12) < 0 ? -1.0f : 1.0f);
    }
  }
  if (accessor.IsSparse && accessor.SparseObject.Count > 0)
  {
    const Loader::Accessor::Sparse& sparse = accessor.SparseObject;
    const size_t n = size_t(sparse.Count), width = indexSize(sparse.IndicesComponentType);
    const char* indices =
      viewBytes(model, sparse.IndicesBufferView, size_t(std::max(0, sparse.IndicesByteOffset)), n * width);
    const char* values =
      viewBytes(model, sparse.ValuesBufferView, size_t(std::max(0, sparse.ValuesByteOffset)), n * 16);
    if (!indices || !values)
    {
      return nullptr;
    }
    for (size_t k = 0; k < n; ++k)
    {
      size_t index = 0;
      if (!readIndex(indices + k * width, sparse.IndicesComponentType, index) || index >= count)
      {
        return nullptr;
      }
      signs->SetValue(vtkIdType(index), readFloat(values + k * 16 + 12) < 0 ? -1.0f : 1.0f);
    }
  }
  return signs;
}
}
