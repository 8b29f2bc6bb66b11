#include "LabShadowBaking.h"

#include <vtkInformation.h>
#include <vtkOpenGLRenderPass.h>
#include <vtkProp.h>
#include <vtkShadowMapBakerPass.h>

#include "vtkLabShadowMaps.h"

namespace lablight
{
bool bakingShadowMap(vtkProp* prop)
{
  // The baker lists itself among the prop's render passes while it draws it.
  vtkInformation* info = prop->GetPropertyKeys();
  const int passes = info ? info->Length(vtkOpenGLRenderPass::RenderPasses()) : 0;
  for (int i = 0; i < passes; ++i)
  {
    vtkObjectBase* pass = info->Get(vtkOpenGLRenderPass::RenderPasses(), i);
    if (vtkShadowMapBakerPass::SafeDownCast(pass) || vtkLabShadowMaps::SafeDownCast(pass))
    {
      return true;
    }
  }
  return false;
}
}
