// The attenuation presets and the one-call scene shading, without rendering.
#include "LabAttenuation.h"
#include "LabShading.h"
#include "vtkLabPolyDataMapper.h"

#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <gtest/gtest.h>

TEST(AttenuationPresets, AreTheTwelveOgreRowsInRangeOrder)
{
  const auto& rows = lablight::attenuationPresets();
  ASSERT_EQ(rows.size(), 12u);
  EXPECT_EQ(rows.front().range, 7);
  EXPECT_EQ(rows.back().range, 3250);
  for (size_t i = 1; i < rows.size(); ++i)
  {
    EXPECT_LT(rows[i - 1].range, rows[i].range);
    EXPECT_GT(rows[i - 1].attenuation.quadratic, rows[i].attenuation.quadratic);
  }
  EXPECT_DOUBLE_EQ(rows[6].attenuation.linear, 0.045);
  EXPECT_DOUBLE_EQ(rows[6].attenuation.quadratic, 0.0075);
}

TEST(AttenuationPresets, ARangeBetweenRowsPicksTheFirstRowThatReachesIt)
{
  EXPECT_EQ(lablight::attenuationForRange(0).preset.range, 7);
  EXPECT_EQ(lablight::attenuationForRange(13).preset.range, 13);
  EXPECT_EQ(lablight::attenuationForRange(13.5).preset.range, 20);
  EXPECT_EQ(lablight::attenuationForRange(599).preset.range, 600);
  EXPECT_FALSE(lablight::attenuationForRange(3250).beyondTable);
}

TEST(AttenuationPresets, BeyondTheLastRowTakesItAndSaysSo)
{
  const lablight::AttenuationChoice choice = lablight::attenuationForRange(5000);
  EXPECT_TRUE(choice.beyondTable);
  EXPECT_EQ(choice.preset.range, 3250);
  EXPECT_DOUBLE_EQ(choice.preset.attenuation.quadratic, 0.000007);
}

TEST(ApplyLabShading, SwapsPlainMappersKeepingTheirInputAndSwitchesModel)
{
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);

  EXPECT_EQ(lablight::applyLabShading(renderer), 0);
  auto* lab = vtkLabPolyDataMapper::SafeDownCast(actor->GetMapper());
  ASSERT_NE(lab, nullptr);
  EXPECT_EQ(lab->GetInputConnection(0, 0), sphere->GetOutputPort());
  EXPECT_FALSE(lab->GetScalarVisibility());
  EXPECT_EQ(lab->GetShadingModel(), lablight::ShadingModel::BlinnPhong);

  EXPECT_EQ(lablight::applyLabShading(renderer, lablight::ShadingModel::Phong), 0);
  EXPECT_EQ(actor->GetMapper(), lab);
  EXPECT_EQ(lab->GetShadingModel(), lablight::ShadingModel::Phong);
}

TEST(ShadingModel, ParsesTheLabsNames)
{
  EXPECT_EQ(lablight::parseShadingModel("blinn-phong"), lablight::ShadingModel::BlinnPhong);
  EXPECT_EQ(lablight::parseShadingModel("phong"), lablight::ShadingModel::Phong);
  EXPECT_FALSE(lablight::parseShadingModel("gouraud"));
  EXPECT_STREQ(lablight::shadingModelName(lablight::ShadingModel::Phong), "phong");
}
