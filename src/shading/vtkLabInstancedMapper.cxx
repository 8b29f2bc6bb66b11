#include "vtkLabInstancedMapper.h"

#include "LabShadowBaking.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkMath.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLCellToVTKCellMap.h>
#include <vtkOpenGLIndexBufferObject.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtkOpenGLVertexArrayObject.h>
#include <vtkOpenGLVertexBufferObject.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtk_glew.h>

#include <algorithm>
#include <string>

vtkStandardNewMacro(vtkLabInstancedMapper);

namespace
{
// VTK's vertex shader reads the attributes vertexMC, normalMC and tangentMC in main: there,
// each copy's are its placement's, so every later use (camera, clipping, lights, passes) sees
// the copy. Tangents take the normals' matrix, as VTK's per-actor code gives them.
void placeEachCopy(std::string& vs)
{
  const size_t main = vs.find("void main()");
  const size_t open = vs.find('{', main);
  if (main == std::string::npos || open == std::string::npos)
  {
    return;
  }
  const std::string head = vs.substr(0, main);
  std::string body = vs.substr(open + 1);
  std::string declarations = "in mat4 instanceMatrix;\n";
  std::string placed = "\n  vec4 copyVertexMC = instanceMatrix * vertexMC;";
  vtkShaderProgram::Substitute(body, "vertexMC", "copyVertexMC", true);
  if (head.find("in vec3 normalMC;") != std::string::npos)
  {
    declarations += "in mat3 instanceNormalMatrix;\n";
    placed += "\n  vec3 copyNormalMC = instanceNormalMatrix * normalMC;";
    vtkShaderProgram::Substitute(body, "normalMC", "copyNormalMC", true);
    if (head.find("in vec3 tangentMC;") != std::string::npos)
    {
      placed += "\n  vec3 copyTangentMC = instanceNormalMatrix * tangentMC;";
      vtkShaderProgram::Substitute(body, "tangentMC", "copyTangentMC", true);
    }
  }
  vs = head + declarations + vs.substr(main, open + 1 - main) + placed + body;
}
}

vtkLabInstancedMapper::vtkLabInstancedMapper()
{
  // The VBO's shift and scale would go between a copy's placement and its vertices.
  this->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
}

vtkLabInstancedMapper::~vtkLabInstancedMapper() = default;

void vtkLabInstancedMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfInstances: " << this->Instances.size() << "\n";
}

void vtkLabInstancedMapper::AddInstance(const vtkMatrix4x4* placement)
{
  std::array<double, 16> elements;
  std::copy(placement->GetData(), placement->GetData() + 16, elements.begin());
  this->Instances.push_back(elements);
  this->InstancesTime.Modified();
  this->Modified();
}

void vtkLabInstancedMapper::GetInstance(vtkIdType i, vtkMatrix4x4* placement) const
{
  placement->DeepCopy(this->Instances.at(static_cast<size_t>(i)).data());
}

void vtkLabInstancedMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->MatrixBuffer->ReleaseGraphicsResources();
  this->NormalBuffer->ReleaseGraphicsResources();
  this->UploadTime = vtkTimeStamp();
  this->BoundTime.clear();
  this->Superclass::ReleaseGraphicsResources(window);
}

void vtkLabInstancedMapper::ComputeBounds()
{
  this->Superclass::ComputeBounds();
  std::array<double, 6> input;
  std::copy(this->Bounds, this->Bounds + 6, input.begin());
  if (this->Instances.empty() || !vtkMath::AreBoundsInitialized(this->Bounds))
  {
    vtkMath::UninitializeBounds(this->Bounds);
    return;
  }
  if (input != this->InputBounds || this->BoundsTime < this->InstancesTime)
  {
    this->InputBounds = input;
    this->CopiesBounds = { VTK_DOUBLE_MAX, VTK_DOUBLE_MIN, VTK_DOUBLE_MAX, VTK_DOUBLE_MIN, VTK_DOUBLE_MAX,
      VTK_DOUBLE_MIN };
    for (const std::array<double, 16>& m : this->Instances)
    {
      for (int corner = 0; corner < 8; ++corner)
      {
        const double p[3] = { input[corner & 1], input[2 + ((corner >> 1) & 1)], input[4 + ((corner >> 2) & 1)] };
        for (int k = 0; k < 3; ++k)
        {
          const double x = m[4 * k] * p[0] + m[4 * k + 1] * p[1] + m[4 * k + 2] * p[2] + m[4 * k + 3];
          this->CopiesBounds[2 * k] = std::min(this->CopiesBounds[2 * k], x);
          this->CopiesBounds[2 * k + 1] = std::max(this->CopiesBounds[2 * k + 1], x);
        }
      }
    }
    this->BoundsTime.Modified();
  }
  std::copy(this->CopiesBounds.begin(), this->CopiesBounds.end(), this->Bounds);
}

void vtkLabInstancedMapper::ReplaceShaderValues(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* actor)
{
  this->Superclass::ReplaceShaderValues(shaders, ren, actor);
  std::string vs = shaders[vtkShader::Vertex]->GetSource();
  placeEachCopy(vs);
  shaders[vtkShader::Vertex]->SetSource(vs);
}

void vtkLabInstancedMapper::UploadInstances(const std::array<double, 4>& depth)
{
  // Nearest first, so that llvmpipe's early depth test skips the shading of hidden copies.
  const double* b = this->InputBounds.data();
  const double centre[3] = { (b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2 };
  std::vector<std::pair<double, size_t>> order(this->Instances.size());
  for (size_t i = 0; i < this->Instances.size(); ++i)
  {
    const std::array<double, 16>& m = this->Instances[i];
    double key = depth[3];
    for (int row = 0; row < 3; ++row)
    {
      key += depth[row] *
        (m[4 * row] * centre[0] + m[4 * row + 1] * centre[1] + m[4 * row + 2] * centre[2] + m[4 * row + 3]);
    }
    order[i] = { -key, i };
  }
  std::sort(order.begin(), order.end());
  std::vector<float> matrices(this->Instances.size() * 16);
  std::vector<float> normals(this->Instances.size() * 9);
  for (size_t i = 0; i < this->Instances.size(); ++i)
  {
    const std::array<double, 16>& m = this->Instances[order[i].second];
    for (int row = 0; row < 4; ++row)
    {
      for (int column = 0; column < 4; ++column)
      {
        matrices[16 * i + 4 * column + row] = static_cast<float>(m[4 * row + column]);
      }
    }
    // The inverse's rows are the inverse transpose's columns, as GLSL reads a mat3.
    double inverse[9] = { m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10] };
    vtkMatrix3x3::Invert(inverse, inverse);
    std::copy(inverse, inverse + 9, normals.begin() + 9 * i);
  }
  this->MatrixBuffer->Upload(matrices, vtkOpenGLBufferObject::ArrayBuffer);
  this->NormalBuffer->Upload(normals, vtkOpenGLBufferObject::ArrayBuffer);
  this->UploadTime.Modified();
}

void vtkLabInstancedMapper::SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, actor);
  vtkTimeStamp& bound = this->BoundTime[&cellBO];
  if (cellBO.AttributeUpdateTime < bound && this->UploadTime < bound)
  {
    return; // the VAO has this upload's attributes
  }
  cellBO.VAO->Bind();
  if (!cellBO.VAO->AddAttributeMatrixWithDivisor(cellBO.Program, this->MatrixBuffer, "instanceMatrix", 0,
        16 * sizeof(float), VTK_FLOAT, 4, false, 1, 4 * sizeof(float)))
  {
    vtkErrorMacro(<< "cannot give the shader its instanceMatrix attribute");
  }
  if (cellBO.Program->IsAttributeUsed("instanceNormalMatrix") &&
    !cellBO.VAO->AddAttributeMatrixWithDivisor(cellBO.Program, this->NormalBuffer, "instanceNormalMatrix", 0,
      9 * sizeof(float), VTK_FLOAT, 3, false, 1, 3 * sizeof(float)))
  {
    vtkErrorMacro(<< "cannot give the shader its instanceNormalMatrix attribute");
  }
  bound.Modified();
}

void vtkLabInstancedMapper::RenderPieceDraw(vtkRenderer* ren, vtkActor* actor)
{
  if (this->Instances.empty())
  {
    return;
  }
  // The eye's z of a point in the placements' space: the view's third row after the actor's matrix.
  vtkNew<vtkMatrix4x4> toEye;
  vtkMatrix4x4::Multiply4x4(ren->GetActiveCamera()->GetViewTransformMatrix(), actor->GetMatrix(), toEye);
  const std::array<double, 4> depth{ toEye->GetElement(2, 0), toEye->GetElement(2, 1), toEye->GetElement(2, 2),
    toEye->GetElement(2, 3) };
  if (this->UploadTime < this->InstancesTime || (depth != this->SortedFor && !lablight::bakingShadowMap(actor)))
  {
    this->UploadInstances(depth);
    this->SortedFor = depth;
  }
  const int representation = actor->GetProperty()->GetRepresentation();
  const bool edges = actor->GetProperty()->GetEdgeVisibility() && representation == VTK_SURFACE && !ren->GetSelector();
  vtkOpenGLState* state = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow())->GetState();
  for (int i = PrimitiveStart; i < (edges ? PrimitiveEnd : PrimitiveTriStrips + 1); ++i)
  {
    this->DrawingVertices = i > PrimitiveTriStrips;
    this->DrawingSelection = false;
    vtkOpenGLHelper& primitive = this->Primitives[i];
    if (!primitive.IBO->IndexCount)
    {
      continue;
    }
    const GLenum mode = this->GetOpenGLMode(representation, i);
    this->UpdateShaders(primitive, ren, actor);
    if (mode == GL_LINES && !this->HaveWideLines(ren, actor))
    {
      state->vtkglLineWidth(actor->GetProperty()->GetLineWidth());
    }
    primitive.IBO->Bind();
    glDrawElementsInstanced(mode, static_cast<GLsizei>(primitive.IBO->IndexCount), GL_UNSIGNED_INT, nullptr,
      static_cast<GLsizei>(this->Instances.size()));
    primitive.IBO->Release();
    if (i < PrimitiveTriStrips)
    {
      this->PrimitiveIDOffset = this->CellCellMap->GetPrimitiveOffsets()[i + 1];
    }
  }
}
