// glTF materials under the lab shading (lab8-lighting.md, "glTF materials"): quads written
// here as .gltf files with PNG maps beside them, imported with vtkLabSceneImporter, against
// the CPU reference of the contract on every pixel of the quad; and assimp's ClearCoatTest,
// whose row and column labels are an emissive map.
#include "LabCheckerTexture.h"
#include "LabFeatureScene.h"
#include "LabLights.h"
#include "LabShading.h"
#include "vtkLabLight.h"
#include "vtkLabSceneImporter.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;
using labtest::Image;

namespace
{
// The contract's tests compare within 2/255; 3 here, as the maps' texels go through 8-bit
// PNGs and the sRGB encoding's steep start.
constexpr double tolerance = 3.0;
constexpr double share = 0.99; // of the quad's pixels

const lablight::LightParameters light = lablight::directionalLight({ -0.6, -0.2, -1 }, { 0.8, 0.8, 0.8 });

double decode(double c)
{
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
double encode(double c)
{
  return c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
}
glm::dvec3 decode(const glm::dvec3& c)
{
  return { decode(c.x), decode(c.y), decode(c.z) };
}

fs::path folder()
{
  static const fs::path made = []
  {
    const fs::path path = fs::temp_directory_path() / ("lablight-gltf-" + std::to_string(::getpid()));
    fs::create_directories(path);
    return path;
  }();
  return made;
}

// The folder goes when the tests end.
class RemoveFolder : public ::testing::Environment
{
  void TearDown() override { fs::remove_all(folder()); }
};
const ::testing::Environment* const removeFolder = ::testing::AddGlobalTestEnvironment(new RemoveFolder);

void writeChecker(const labtest::Checker& checker, const std::string& name)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(labtest::makeCheckerTexture(checker)->GetInput());
  writer->SetFileName((folder() / name).string().c_str());
  writer->Write();
}

// The quad -1..1 at z = 0 facing +z (glTF's texture coordinates: v down the image; mirrored,
// u runs along -x), its tangents when given, and the material; its maps (PNGs in the
// folder) filtered nearest.
std::string gltfQuad(const std::string& material, const std::vector<std::string>& images,
  const std::optional<glm::dvec4>& tangent = std::nullopt, bool mirrored = false)
{
  const float positions[] = { -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0 };
  const float normals[] = { 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1 };
  const float u0 = mirrored ? 1 : 0, u1 = 1 - u0;
  const float uvs[] = { u0, 1, u1, 1, u1, 0, u0, 0 };
  const std::uint16_t indices[] = { 0, 1, 2, 0, 2, 3 };
  std::string bytes;
  const auto add = [&bytes](const void* data, size_t size)
  { bytes.append(static_cast<const char*>(data), size); };
  add(positions, sizeof positions);
  add(normals, sizeof normals);
  add(uvs, sizeof uvs);
  add(indices, sizeof indices);
  if (tangent)
  {
    for (int i = 0; i < 4; ++i)
    {
      const float t[] = { float(tangent->x), float(tangent->y), float(tangent->z), float(tangent->w) };
      add(t, sizeof t);
    }
  }
  const std::string bin = "quad-" + std::to_string(std::hash<std::string>()(material + bytes)) + ".bin";
  std::ofstream(folder() / bin, std::ios::binary) << bytes;
  std::string imageList, textureList;
  for (size_t i = 0; i < images.size(); ++i)
  {
    imageList += std::string(i ? ", " : "") + R"({"uri": ")" + images[i] + R"("})";
    textureList += std::string(i ? ", " : "") + R"({"source": )" + std::to_string(i) + R"(, "sampler": 0})";
  }
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "materials": [)" +
    material + R"(],
    "samplers": [{"magFilter": 9728, "minFilter": 9728}],
    "images": [)" +
    imageList + R"(], "textures": [)" + textureList + R"(],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2)" +
    (tangent ? R"(, "TANGENT": 4)" : "") + R"(}, "indices": 3, "material": 0}]}],
    "buffers": [{"byteLength": )" +
    std::to_string(bytes.size()) + R"(, "uri": ")" + bin + R"("}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 48},
      {"buffer": 0, "byteOffset": 96, "byteLength": 32}, {"buffer": 0, "byteOffset": 128, "byteLength": 12},
      {"buffer": 0, "byteOffset": 140, "byteLength": 64}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0]},
      {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
      {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
      {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"},
      {"bufferView": 4, "componentType": 5126, "count": 4, "type": "VEC4"}]})";
}

// The quad's render in the feature scene under `light` (or, with `fileLights`, under the
// file's own lights alone, given back there), in the colour space given.
Image render(const std::string& name, const std::string& gltf, lablight::ColorSpace space,
  std::vector<vtkSmartPointer<vtkLight>>* fileLights = nullptr)
{
  const fs::path path = folder() / name;
  std::ofstream(path) << gltf;
  labtest::FeatureScene scene = labtest::featureScene(labtest::Shading::Lab,
    [&](vtkRenderer* r)
    {
      if (!fileLights)
      {
        r->AddLight(lablight::makeLight(light));
      }
      vtkNew<vtkLabSceneImporter> importer;
      importer->SetFileName(path.string().c_str());
      importer->SetRenderWindow(r->GetRenderWindow());
      importer->Update();
      EXPECT_EQ(importer->GetErrorMessage(), "");
      EXPECT_EQ(importer->GetImportedActors().size(), 1u);
      if (fileLights)
      {
        *fileLights = importer->GetImportedLights();
      }
    });
  if (!scene.window)
  {
    return {};
  }
  lablight::setLabLook(scene.renderer, { lablight::ShadingModel::BlinnPhong, true, space });
  const Image image = labtest::grab(scene.window);
  labtest::writePng(image, (folder() / (name + "." + lablight::colorSpaceName(space) + ".png")).string()); // for a look when it fails
  return image;
}

// The share of the quad's pixels within the tolerance of `expected` (the linear colour at a
// world point of the quad, before encoding).
double shareWithin(const Image& image, lablight::ColorSpace space, const std::function<glm::dvec3(glm::dvec3)>& expected)
{
  return labtest::shareOfQuadWithin(image, tolerance,
    [&](glm::dvec3 p)
    {
      glm::dvec3 c = glm::min(expected(p), glm::dvec3(1.0));
      return space == lablight::ColorSpace::SRGB ? glm::dvec3(encode(c.x), encode(c.y), encode(c.z)) : c;
    });
}

labref::Lights eyeLights(lablight::ColorSpace space)
{
  labref::Lights lights;
  lights.directional.push_back(light);
  if (space == lablight::ColorSpace::SRGB)
  {
    lights.directional[0].colour = { decode(0.8), decode(0.8), decode(0.8) };
  }
  return lights;
}

// Metallic 0, roughness 1: Ks 0.04 and Ns 1 (LabPbrMaterial.h).
labref::Material dull(const glm::dvec3& base)
{
  labref::Material material;
  material.base = base;
  material.spec = glm::dvec3(0.04);
  material.ns = 1;
  return material;
}

// The texture coordinates of a world point of the quad, as VTK reads the PNG (row 0 at v 0).
glm::dvec2 uvAt(const glm::dvec3& p)
{
  return { (p.x + 1) / 2, (p.y + 1) / 2 };
}

const labtest::Checker emissiveChecker = [] {
  labtest::Checker checker;
  checker.cells = 4;
  checker.even = { 230, 180, 40 };
  checker.odd = { 20, 90, 160 };
  return checker;
}();
}

// baseColorFactor 0.2, 0.1, 0.05 is linear: under srgb it is not decoded (decoded, it would
// be 0.033, 0.010, 0.004: much too dark); in the linear look it is used as written too.
TEST(GltfMaterials, FactorsStayLinearInBothLooks)
{
  const glm::dvec3 base(0.2, 0.1, 0.05);
  const std::string gltf = gltfQuad(R"({"pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.1, 0.05, 1],
    "metallicFactor": 0, "roughnessFactor": 1}})", {});
  for (lablight::ColorSpace space : { lablight::ColorSpace::SRGB, lablight::ColorSpace::Linear })
  {
    const Image image = render("factor.gltf", gltf, space);
    ASSERT_GT(image.width, 0);
    const labref::Lights lights = eyeLights(space);
    EXPECT_GE(shareWithin(image, space,
                [&](glm::dvec3 p) { return labref::shade(p, { 0, 0, 1 }, dull(base), lights, labref::Model::BlinnPhong); }),
      share)
      << lablight::colorSpaceName(space);
  }
}

// Emission is the emissive factor times the emissive map's texel (decoded under srgb, as
// map_Ke's), added after the lights: a material with no base-colour map, whose emissive map
// VTK 9.1 drops.
TEST(GltfMaterials, EmissionIsTheEmissiveMapTimesItsFactor)
{
  writeChecker(emissiveChecker, "glow.png");
  const glm::dvec3 factor(1, 0.5, 0.25);
  const std::string gltf = gltfQuad(R"({"pbrMetallicRoughness": {"baseColorFactor": [0.1, 0.1, 0.1, 1],
    "metallicFactor": 0, "roughnessFactor": 1}, "emissiveFactor": [1, 0.5, 0.25], "emissiveTexture": {"index": 0}})",
    { "glow.png" });
  for (lablight::ColorSpace space : { lablight::ColorSpace::SRGB, lablight::ColorSpace::Linear })
  {
    const Image image = render("glow.gltf", gltf, space);
    ASSERT_GT(image.width, 0);
    const labref::Lights lights = eyeLights(space);
    const auto expected = [&](glm::dvec3 p)
    {
      const glm::dvec3 texel = emissiveChecker.texel(uvAt(p));
      const glm::dvec3 glow = factor * (space == lablight::ColorSpace::SRGB ? decode(texel) : texel);
      return labref::shade(p, { 0, 0, 1 }, dull(glm::dvec3(0.1)), lights, labref::Model::BlinnPhong) + glow;
    };
    EXPECT_GE(shareWithin(image, space, expected), share) << lablight::colorSpaceName(space);
  }
}

// The normal texture tilts the normal as a normal map: N = T n.x + B n.y + N n.z, with the
// file's tangent T (here across the texture's u, to tell it from a computed one) and
// B = cross(N, T) w; without TANGENT, T along u and B along the image's up.
TEST(GltfMaterials, TheNormalTextureTiltsTheNormal)
{
  labtest::Checker map;
  map.cells = 2;
  map.even = map.odd = { 170, 160, 230 }; // a tilt towards +x and +y of the texture
  writeChecker(map, "normal.png");
  glm::dvec3 n = glm::normalize(glm::dvec3(map.even) / 255.0 * 2.0 - 1.0);
  const std::string material = R"({"pbrMetallicRoughness": {"baseColorFactor": [0.7, 0.6, 0.5, 1],
    "metallicFactor": 0, "roughnessFactor": 1}, "normalTexture": {"index": 0}})";
  struct Case
  {
    const char* name;
    std::optional<glm::dvec4> tangent;
    glm::dvec3 t, b; // the tangent frame the map is read in, in world (and eye) space
  };
  for (const Case& c : { Case{ "file tangents", glm::dvec4(0, 1, 0, 1), { 0, 1, 0 }, { -1, 0, 0 } },
         Case{ "computed tangents", std::nullopt, { 1, 0, 0 }, { 0, 1, 0 } } })
  {
    const glm::dvec3 normal = glm::normalize(c.t * n.x + c.b * n.y + glm::dvec3(0, 0, 1) * n.z);
    for (lablight::ColorSpace space : { lablight::ColorSpace::SRGB, lablight::ColorSpace::Linear })
    {
      const Image image = render("normal.gltf", gltfQuad(material, { "normal.png" }, c.tangent), space);
      ASSERT_GT(image.width, 0);
      const labref::Lights lights = eyeLights(space);
      const glm::dvec3 base(0.7, 0.6, 0.5);
      const glm::dvec3 middle = labtest::eyePoint(80, 60);
      ASSERT_GT(glm::length(labref::shade(middle, normal, dull(base), lights, labref::Model::BlinnPhong) -
                  labref::shade(middle, { 0, 0, 1 }, dull(base), lights, labref::Model::BlinnPhong)) *
          255,
        10.0)
        << "a tilt that shows";
      EXPECT_GE(shareWithin(image, space,
                  [&](glm::dvec3 p) { return labref::shade(p, normal, dull(base), lights, labref::Model::BlinnPhong); }),
        share)
        << c.name << ", " << lablight::colorSpaceName(space);
    }
  }
}

// Mirrored texture coordinates (u along -x): the file's tangent is -x and its w -1, so that
// B = cross(N, T) w is +y, the way v runs. VTK drops w; with B = cross(N, T) the map's tilt
// along v would go the other way (a tilt along v only here, so that nothing else hides it).
// Without TANGENT the lab's own tangents find the same frame from the texture coordinates.
TEST(GltfMaterials, TangentsWithNegativeWMirrorTheBitangent)
{
  labtest::Checker map;
  map.cells = 2;
  map.even = map.odd = { 128, 210, 200 }; // a tilt towards +v
  writeChecker(map, "tilt-v.png");
  const glm::dvec3 n = glm::normalize(glm::dvec3(map.even) / 255.0 * 2.0 - 1.0);
  const std::string material = R"({"pbrMetallicRoughness": {"baseColorFactor": [0.7, 0.6, 0.5, 1],
    "metallicFactor": 0, "roughnessFactor": 1}, "normalTexture": {"index": 0}})";
  const glm::dvec3 t(-1, 0, 0), b(0, 1, 0);
  const glm::dvec3 normal = glm::normalize(t * n.x + b * n.y + glm::dvec3(0, 0, 1) * n.z);
  const glm::dvec3 signIgnored = glm::normalize(t * n.x - b * n.y + glm::dvec3(0, 0, 1) * n.z);
  const glm::dvec3 base(0.7, 0.6, 0.5);
  for (const auto& [name, tangent] : { std::pair<const char*, std::optional<glm::dvec4>>{ "file tangents, w -1",
                                         glm::dvec4(-1, 0, 0, -1) },
         std::pair<const char*, std::optional<glm::dvec4>>{ "computed tangents", std::nullopt } })
  {
    const lablight::ColorSpace space = lablight::ColorSpace::Linear;
    const Image image = render("mirrored.gltf", gltfQuad(material, { "tilt-v.png" }, tangent, true), space);
    ASSERT_GT(image.width, 0);
    const labref::Lights lights = eyeLights(space);
    const glm::dvec3 middle = labtest::eyePoint(80, 60);
    ASSERT_GT(glm::length(labref::shade(middle, normal, dull(base), lights, labref::Model::BlinnPhong) -
                labref::shade(middle, signIgnored, dull(base), lights, labref::Model::BlinnPhong)) *
        255,
      20.0)
      << "the sign shows";
    EXPECT_GE(shareWithin(image, space,
                [&](glm::dvec3 p) { return labref::shade(p, normal, dull(base), lights, labref::Model::BlinnPhong); }),
      share)
      << name;
  }
}

// The file's KHR_lights_punctual point light (at its node's translation, colour times
// intensity, VTK's attenuation for its range: 1 / (1 + d^2 / (range^2 0.01))) lights the
// quad as lablight's imported lights do: a vtkLabLight with the lab's strengths, the whole
// default ambient its own as it is the only light; 99% of the quad within 3/255.
TEST(GltfMaterials, TheFilesPointLightIsALabLight)
{
  std::string gltf = gltfQuad(R"({"pbrMetallicRoughness": {"baseColorFactor": [0.7, 0.6, 0.5, 1],
    "metallicFactor": 0, "roughnessFactor": 1}})", {});
  const auto replace = [&gltf](const std::string& from, const std::string& to)
  {
    const size_t at = gltf.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    gltf.replace(at, from.size(), to);
  };
  replace(R"("scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],)",
    R"("scenes": [{"nodes": [0, 1]}], "nodes": [{"mesh": 0},
      {"translation": [0.4, 0.3, 1.2], "extensions": {"KHR_lights_punctual": {"light": 0}}}],
    "extensionsUsed": ["KHR_lights_punctual"],
    "extensions": {"KHR_lights_punctual": {"lights": [{"type": "point", "color": [1, 0.9, 0.8],
      "intensity": 1.5, "range": 12}]}},)");
  std::vector<vtkSmartPointer<vtkLight>> fileLights;
  const Image image = render("point-light.gltf", gltf, lablight::ColorSpace::Linear, &fileLights);
  ASSERT_GT(image.width, 0);
  ASSERT_EQ(fileLights.size(), 1u);
  auto* lab = vtkLabLight::SafeDownCast(fileLights[0]);
  ASSERT_NE(lab, nullptr) << "the file's light is the lab's";
  EXPECT_DOUBLE_EQ(lab->GetAmbientStrength(), lablight::defaultAmbientStrength);
  EXPECT_DOUBLE_EQ(lab->GetSpecularStrength(), lablight::defaultSpecularStrength);
  labref::Lights lights;
  lights.point.push_back(lablight::pointLight({ 0.4, 0.3, 1.2 - 5 }, { 1, 0, 1 / (12 * 12 * 0.01) }, { 1.5, 1.35, 1.2 }));
  EXPECT_GE(shareWithin(image, lablight::ColorSpace::Linear,
              [&](glm::dvec3 p)
              { return labref::shade(p, { 0, 0, 1 }, dull({ 0.7, 0.6, 0.5 }), lights, labref::Model::BlinnPhong); }),
    share);
}

// assimp's ClearCoatTest: its row and column labels are black, lit by an emissive map of
// white strips with dark text, which VTK 9.1 drops (white bars).
TEST(GltfMaterials, ClearCoatTestsLabelsAreReadable)
{
  const std::string path = "/usr/share/assimp/models/glTF2/ClearCoat-glTF/ClearCoatTest.gltf";
  ASSERT_TRUE(fs::exists(path)) << "assimp-testmodels (packages.txt)";
  vtkSmartPointer<vtkRenderWindow> window = labtest::startWindow(1280, 720);
  ASSERT_TRUE(window);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkLabSceneImporter> importer;
  importer->SetFileName(path.c_str());
  importer->SetRenderWindow(window);
  importer->Update();
  ASSERT_EQ(importer->GetErrorMessage(), "");
  renderer->AddLight(lablight::makeHeadlight());
  lablight::applyLabShading(renderer);
  lablight::setLabLook(renderer, { lablight::ShadingModel::BlinnPhong, true, lablight::ColorSpace::SRGB });
  // The label "Y0_Label_SimpleCoating" (4 x 0.46, at -5.36, 5.25) seen straight on from
  // 0.75 in front: the strip fills the view, the middle of its text "Simple coating" in it.
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(-5.36, 5.25, 0);
  camera->SetPosition(-5.36, 5.25, 0.75);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(30);
  renderer->ResetCameraClippingRange();
  const Image image = labtest::grab(window);
  int light = 0, dark = 0;
  for (int y = 0; y < image.height; ++y)
  {
    for (int x = 0; x < image.width; ++x)
    {
      const std::uint8_t* p = image.at(x, y);
      const int grey = (p[0] + p[1] + p[2]) / 3;
      light += grey > 200;
      dark += grey < 80;
    }
  }
  const int pixels = image.width * image.height;
  EXPECT_GT(light, pixels / 2) << "the white strip";
  EXPECT_GT(dark, pixels / 100) << "its dark text";
}
