// The lab's two specular models: Blinn-Phong (the default) and Phong (for comparison).
#ifndef LabShadingModel_h
#define LabShadingModel_h

#include <optional>
#include <string_view>

namespace lablight
{
enum class ShadingModel
{
  BlinnPhong, // "blinn-phong": the half vector H = normalize(L + V)
  Phong,      // "phong": the reflection vector R = reflect(-L, N)
};

std::optional<ShadingModel> parseShadingModel(std::string_view name);
const char* shadingModelName(ShadingModel model);
}

#endif
