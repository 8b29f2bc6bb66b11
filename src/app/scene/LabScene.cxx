#include "LabScene.h"

#include "LabCheckedJson.h"
#include "LabDataFiles.h"
#include "LabError.h"
#include "LabExitCode.h"
#include "LabJsonFile.h"
#include "LabValueRanges.h"

#include <filesystem>
#include <fstream>
#include <set>

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace lablight
{
namespace
{
LightParameters readLight(const Checked& node)
{
  LightParameters light;
  node.onlyKeys({ "type", "direction", "position", "color", "ambient", "specular", "range", "attenuation",
    "follow_camera", "inner_cone", "outer_cone", "shadows" });
  const std::string type = node.at("type").oneOf({ "directional", "point", "spot" });
  if (type == "directional")
  {
    node.onlyKeys({ "type", "direction", "color", "ambient", "specular", "follow_camera", "shadows" });
    light.direction = node.at("direction").direction();
  }
  else
  {
    if (type == "point")
    {
      node.onlyKeys(
        { "type", "position", "color", "ambient", "specular", "range", "attenuation", "follow_camera", "shadows" });
      light.type = LightParameters::Type::Point;
    }
    else
    {
      light.type = LightParameters::Type::Spot;
      light.direction = node.at("direction").direction();
      if (node.has("inner_cone"))
      {
        light.innerCone = node.at("inner_cone").number(range::cone);
      }
      if (node.has("outer_cone"))
      {
        light.outerCone = node.at("outer_cone").number(range::cone);
      }
      if (std::string why = coneProblem(light.innerCone, light.outerCone); !why.empty())
      {
        node.at(node.has("inner_cone") ? "inner_cone" : "outer_cone").fail(why);
      }
    }
    light.position = node.at("position").vec3(range::coordinate);
    if (node.has("range") && node.has("attenuation"))
    {
      node.at("attenuation").fail("give range or attenuation, not both");
    }
    if (node.has("range"))
    {
      light.range = node.at("range").number(range::lightRange);
    }
    if (node.has("attenuation"))
    {
      const Vec3 k = node.at("attenuation").vec3(range::coefficient);
      light.attenuation = { k[0], k[1], k[2] };
      if (std::string why = attenuationProblem(light.attenuation); !why.empty())
      {
        node.at("attenuation").fail(why);
      }
    }
  }
  if (node.has("color"))
  {
    light.colour = node.at("color").vec3(range::lightColour);
  }
  if (node.has("ambient"))
  {
    light.ambient = node.at("ambient").number(range::strength);
  }
  if (node.has("specular"))
  {
    light.specular = node.at("specular").number(range::strength);
  }
  if (node.has("follow_camera"))
  {
    light.followCamera = node.at("follow_camera").boolean();
  }
  if (node.has("shadows"))
  {
    light.shadows = node.at("shadows").boolean();
  }
  return light;
}

Vec3 readScale(const Checked& node)
{
  if (node.has("scale"))
  {
    const Checked scale = node.at("scale"); // one number, or three
    if (!scale.isNumber())
    {
      return scale.vec3(range::scale);
    }
    const double uniform = scale.number(range::scale);
    return { uniform, uniform, uniform };
  }
  return { 1, 1, 1 };
}

MaterialSpec readMaterial(const Checked& node)
{
  node.onlyKeys({ "Kd", "Ks", "Ns", "emission" });
  MaterialSpec material;
  if (node.has("Kd"))
  {
    material.kd = node.at("Kd").vec3(range::unitColour);
  }
  if (node.has("Ks"))
  {
    material.ks = node.at("Ks").vec3(range::unitColour);
  }
  if (node.has("Ns"))
  {
    material.ns = node.at("Ns").number(range::shininess);
  }
  if (node.has("emission"))
  {
    material.emission = node.at("emission").vec3(range::unitColour);
  }
  return material;
}

// The look keys of a data object, named as the options that give them (README).
DataLook readLook(const Checked& node)
{
  DataLook look;
  if (node.has("scalars"))
  {
    look.scalars = parseScalars(node.at("scalars").string());
    if (!look.scalars)
    {
      node.at("scalars").fail("expected an array name");
    }
  }
  if (node.has("colormap"))
  {
    look.colormap =
      parseColormap(node.at("colormap").oneOf({ "viridis", "inferno", "cool-warm", "grayscale", "rainbow" }));
  }
  if (node.has("range"))
  {
    const std::vector<Checked> bounds = node.at("range").array();
    if (bounds.size() != 2)
    {
      node.at("range").fail("expected [MIN, MAX]");
    }
    look.range = { bounds[0].number(range::coordinate), bounds[1].number(range::coordinate) };
    if ((*look.range)[0] > (*look.range)[1])
    {
      node.at("range").fail("MIN is above MAX");
    }
  }
  if (node.has("scalar_bar"))
  {
    look.scalarBar = node.at("scalar_bar").boolean();
  }
  if (node.has("nan_color"))
  {
    look.nanColour = node.at("nan_color").vec3(range::unitColour);
  }
  if (node.has("representation"))
  {
    look.representation =
      parseRepresentation(node.at("representation").oneOf({ "surface", "wireframe", "points", "surface-with-edges" }));
  }
  if (node.has("point_size"))
  {
    look.pointSize = node.at("point_size").number(range::pixels);
  }
  if (node.has("line_width"))
  {
    look.lineWidth = node.at("line_width").number(range::pixels);
  }
  if (node.has("opacity"))
  {
    look.opacity = node.at("opacity").number(range::unitColour);
  }
  if (node.has("material"))
  {
    look.material = readMaterial(node.at("material"));
  }
  if (node.has("iso"))
  {
    look.iso.emplace();
    for (const Checked& value : node.at("iso").array())
    {
      look.iso->push_back(value.number(range::coordinate));
    }
    if (look.iso->empty())
    {
      node.at("iso").fail("expected at least one value");
    }
  }
  if (node.has("iso_array"))
  {
    look.isoArray = node.at("iso_array").string();
  }
  return look;
}

void readObject(const Checked& node, const fs::path& folder, Scene& scene)
{
  if (node.has("scatter"))
  {
    node.onlyKeys({ "scatter" });
    const Checked scatter = node.at("scatter");
    scatter.onlyKeys({ "model", "count", "seed", "min", "max", "scale", "random_yaw", "min_distance" });
    ScatterSpec spec;
    spec.model = scatter.at("model").modelPath(folder);
    spec.count = static_cast<int>(scatter.at("count").integer(1, 100000));
    if (scatter.has("seed"))
    {
      spec.seed = static_cast<unsigned>(scatter.at("seed").integer(0, 4294967295LL));
    }
    spec.min = scatter.at("min").vec3(range::coordinate);
    spec.max = scatter.at("max").vec3(range::coordinate);
    for (int k = 0; k < 3; ++k)
    {
      if (spec.max[k] < spec.min[k])
      {
        scatter.at("max").fail("each component must be at least min's");
      }
    }
    if (scatter.has("scale"))
    {
      spec.scale = scatter.at("scale").number(range::scale);
    }
    if (scatter.has("random_yaw"))
    {
      spec.randomYaw = scatter.at("random_yaw").boolean();
    }
    if (scatter.has("min_distance"))
    {
      spec.minDistance = scatter.at("min_distance").number(range::distance);
    }
    scene.scatters.push_back(spec);
    return;
  }
  ObjectSpec object;
  if (node.has("data"))
  {
    node.onlyKeys({ "data", "position", "rotation", "scale", "scalars", "colormap", "range", "scalar_bar", "nan_color",
      "representation", "point_size", "line_width", "opacity", "material", "iso", "iso_array" });
    object.model = node.at("data").modelPath(folder);
    if (!isDataFile(object.model) && !isImportedScene(object.model))
    {
      node.at("data").fail("not a data file (.vtp .vtu .vts .vtr .vti .vtk .vtm .stl .ply .gltf .glb .3ds .wrl)");
    }
    object.look = readLook(node);
  }
  else
  {
    node.onlyKeys({ "model", "position", "rotation", "scale" });
    object.model = node.at("model").modelPath(folder);
  }
  if (node.has("position"))
  {
    object.position = node.at("position").vec3(range::coordinate);
  }
  if (node.has("rotation"))
  {
    object.rotation = node.at("rotation").vec3(range::rotation);
  }
  object.scale = readScale(node);
  scene.objects.push_back(object);
}

void readInteraction(const Checked& node, InteractionSpec& interaction)
{
  node.onlyKeys({ "frame_budget", "image_reduction", "decimation", "fps" });
  if (node.has("frame_budget"))
  {
    interaction.frameBudgetMs = node.at("frame_budget").number(range::frameBudget);
  }
  if (node.has("image_reduction"))
  {
    interaction.imageReduction = node.at("image_reduction").boolean();
  }
  if (node.has("decimation"))
  {
    interaction.decimation = node.at("decimation").boolean();
  }
  if (node.has("fps"))
  {
    interaction.fps = node.at("fps").boolean();
  }
}

void readCamera(const Checked& node, CameraSpec& camera)
{
  node.onlyKeys({ "position", "focal_point", "view_up", "view_angle", "up" });
  if (node.has("up"))
  {
    camera.upAxis = parseUpAxis(node.at("up").oneOf({ "+x", "-x", "+y", "-y", "+z", "-z" }));
  }
  if (node.has("position"))
  {
    camera.position = node.at("position").vec3(range::coordinate);
  }
  if (node.has("focal_point"))
  {
    camera.focalPoint = node.at("focal_point").vec3(range::coordinate);
  }
  if (node.has("view_up"))
  {
    camera.viewUp = node.at("view_up").direction();
  }
  if (node.has("view_angle"))
  {
    camera.viewAngle = node.at("view_angle").number(range::viewAngle);
  }
  if (camera.position && camera.focalPoint)
  {
    if (std::string why = lookProblem(*camera.position, *camera.focalPoint); !why.empty())
    {
      node.at("focal_point").fail(why);
    }
    if (std::string why = camera.viewUp ? viewUpProblem(*camera.position, *camera.focalPoint, *camera.viewUp) : "";
        !why.empty())
    {
      node.at("view_up").fail(why);
    }
  }
}
}

std::optional<Vec3> parseUpAxis(const std::string& name)
{
  if (name.size() != 2 || (name[0] != '+' && name[0] != '-') || name[1] < 'x' || name[1] > 'z')
  {
    return std::nullopt;
  }
  Vec3 axis{ 0, 0, 0 };
  axis[size_t(name[1] - 'x')] = name[0] == '+' ? 1 : -1;
  return axis;
}

std::string fileProblem(const std::string& path)
{
  std::error_code error;
  if (!fs::is_regular_file(path, error))
  {
    return path + ": " + (fs::exists(path, error) ? "not a regular file" : "no such file");
  }
  return std::ifstream(path) ? std::string() : path + ": cannot be read";
}

std::uintmax_t modelBytes(const Scene& scene)
{
  std::set<std::string> models;
  for (const ObjectSpec& object : scene.objects)
  {
    models.insert(object.model);
  }
  for (const ScatterSpec& spec : scene.scatters)
  {
    models.insert(spec.model);
  }
  std::uintmax_t bytes = 0;
  for (const std::string& model : models)
  {
    std::error_code error;
    const std::uintmax_t size = fs::file_size(model, error);
    bytes += error ? 0 : size;
  }
  return bytes;
}

Scene loadScene(const std::string& path)
{
  if (std::string why = fileProblem(path); !why.empty())
  {
    throw Error(exitcode::badInput, why);
  }
  const json document = readJsonFile(path);
  const Checked root(document, "", path);
  root.onlyKeys({ "version", "description", "camera", "background", "shading", "color_space", "anti_aliasing", "lights",
    "shadow_resolution", "shadow_kernel", "interaction", "objects" });
  if (root.has("version") && root.at("version").integer(0, 1000) != 1)
  {
    root.at("version").fail("unsupported version (this lablight reads version 1)");
  }
  if (root.has("description"))
  {
    root.at("description").string();
  }
  Scene scene;
  if (root.has("camera"))
  {
    readCamera(root.at("camera"), scene.camera);
  }
  if (root.has("background"))
  {
    scene.background = root.at("background").vec3(range::unitColour);
  }
  if (root.has("shading"))
  {
    scene.shading = parseShadingModel(root.at("shading").oneOf({ "blinn-phong", "phong" }));
  }
  if (root.has("color_space"))
  {
    scene.colorSpace = parseColorSpace(root.at("color_space").oneOf({ "linear", "srgb" }));
  }
  if (root.has("anti_aliasing"))
  {
    scene.antiAliasing = parseAntiAliasing(root.at("anti_aliasing").oneOf({ "none", "fxaa", "msaa" }));
  }
  if (root.has("shadow_resolution"))
  {
    scene.shadowResolution = int(root.at("shadow_resolution").integer(16, 16384));
  }
  if (root.has("shadow_kernel"))
  {
    const Checked kernel = root.at("shadow_kernel");
    scene.shadowKernel = int(kernel.integer(1, 7));
    if (*scene.shadowKernel % 2 == 0)
    {
      kernel.fail("expected 1, 3, 5 or 7");
    }
  }
  if (root.has("interaction"))
  {
    readInteraction(root.at("interaction"), scene.interaction);
  }
  if (root.has("lights"))
  {
    scene.lights.emplace();
    for (const Checked& light : root.at("lights").array())
    {
      scene.lights->push_back(readLight(light));
    }
  }
  const fs::path folder = fs::path(path).parent_path();
  if (root.has("objects"))
  {
    for (const Checked& object : root.at("objects").array())
    {
      readObject(object, folder, scene);
    }
  }
  return scene;
}

Scene sceneFromFiles(const std::vector<std::string>& files)
{
  Scene scene;
  for (const std::string& file : files)
  {
    const std::string extension = lowerExtension(file);
    if (extension == ".obj" || isDataFile(file) || isImportedScene(file))
    {
      if (std::string why = fileProblem(file); !why.empty())
      {
        throw Error(exitcode::badInput, why);
      }
      ObjectSpec object;
      object.model = file;
      scene.objects.push_back(object);
      continue;
    }
    if (extension != ".json")
    {
      throw Error(exitcode::badInput,
        file +
          ": not an .obj model, a .json scene or a data file (.vtp .vtu .vts .vtr .vti .vtk .vtm .stl .ply .gltf "
          ".glb .3ds .wrl)");
    }
    const Scene more = loadScene(file);
    scene.objects.insert(scene.objects.end(), more.objects.begin(), more.objects.end());
    scene.scatters.insert(scene.scatters.end(), more.scatters.begin(), more.scatters.end());
    overlaySettings(scene, more);
  }
  return scene;
}

void overlaySettings(Scene& scene, const Scene& given)
{
  replaceIfGiven(scene.camera.position, given.camera.position);
  replaceIfGiven(scene.camera.focalPoint, given.camera.focalPoint);
  replaceIfGiven(scene.camera.viewUp, given.camera.viewUp);
  replaceIfGiven(scene.camera.viewAngle, given.camera.viewAngle);
  replaceIfGiven(scene.camera.upAxis, given.camera.upAxis);
  replaceIfGiven(scene.background, given.background);
  replaceIfGiven(scene.shading, given.shading);
  replaceIfGiven(scene.colorSpace, given.colorSpace);
  replaceIfGiven(scene.antiAliasing, given.antiAliasing);
  replaceIfGiven(scene.lights, given.lights);
  replaceIfGiven(scene.shadowResolution, given.shadowResolution);
  replaceIfGiven(scene.shadowKernel, given.shadowKernel);
  replaceIfGiven(scene.interaction.frameBudgetMs, given.interaction.frameBudgetMs);
  replaceIfGiven(scene.interaction.imageReduction, given.interaction.imageReduction);
  replaceIfGiven(scene.interaction.decimation, given.interaction.decimation);
  replaceIfGiven(scene.interaction.fps, given.interaction.fps);
}
}
