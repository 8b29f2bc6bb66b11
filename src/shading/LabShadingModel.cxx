#include "LabShadingModel.h"

namespace lablight
{
std::optional<ShadingModel> parseShadingModel(std::string_view name)
{
  if (name == "blinn-phong")
  {
    return ShadingModel::BlinnPhong;
  }
  if (name == "phong")
  {
    return ShadingModel::Phong;
  }
  return std::nullopt;
}

const char* shadingModelName(ShadingModel model)
{
  return model == ShadingModel::Phong ? "phong" : "blinn-phong";
}
}
