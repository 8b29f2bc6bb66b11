#include "LabManifest.h"

#include "LabCheckedJson.h"
#include "LabJsonFile.h"
#include "LabScene.h"

#include <cctype>
#include <set>

namespace fs = std::filesystem;

namespace lablight
{
namespace
{
constexpr ValueRange timeoutRange{ 0.001, 86400 };

// A folder name: letters, digits, '.', '-' and '_', not starting with '.'.
bool safeName(const std::string& name)
{
  if (name.empty() || name.size() > 200 || name[0] == '.')
  {
    return false;
  }
  for (char c : name)
  {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_')
    {
      return false;
    }
  }
  return true;
}

BatchCase readCase(const Checked& node, const fs::path& folder, double timeout)
{
  node.onlyKeys(
    { "name", "scene", "model", "options", "baseline", "metric", "threshold", "tolerance", "backend", "timeout" });
  BatchCase item;
  item.name = node.at("name").string();
  if (!safeName(item.name))
  {
    node.at("name").fail("'" + item.name + "' is no folder name (letters, digits, '.', '-' and '_')");
  }
  if (node.has("scene") == node.has("model"))
  {
    node.fail("give a scene or a model, one of them");
  }
  item.input = node.at(node.has("scene") ? "scene" : "model").modelPath(folder);
  if (node.has("options"))
  {
    for (const Checked& option : node.at("options").array())
    {
      item.options.push_back(option.string());
    }
  }
  const std::string baseline = node.at("baseline").string();
  item.baseline = (fs::path(baseline).is_absolute() ? fs::path(baseline) : folder / baseline).lexically_normal();
  if (node.has("metric"))
  {
    item.metric = node.at("metric").oneOf({ "vtk", "ssim", "pixels" });
  }
  if (node.has("threshold"))
  {
    item.threshold = node.at("threshold").number({ 0, 2 }); // every score is at most 2
  }
  if (node.has("tolerance"))
  {
    item.tolerance = static_cast<int>(node.at("tolerance").integer(0, 255));
  }
  if (node.has("backend"))
  {
    item.backend = node.at("backend").oneOf({ "auto", "egl", "osmesa", "x" });
  }
  item.timeout = node.has("timeout") ? node.at("timeout").number(timeoutRange) : timeout;
  return item;
}
}

Manifest loadManifest(const std::string& path)
{
  if (std::string why = fileProblem(path); !why.empty())
  {
    throw Error(exitcode::badInput, why);
  }
  const nlohmann::json document = readJsonFile(path);
  const Checked root(document, "", path);
  root.onlyKeys({ "version", "description", "timeout", "cases" });
  if (root.has("version") && root.at("version").integer(0, 1000) != 1)
  {
    root.at("version").fail("unsupported version (this lablight reads version 1)");
  }
  if (root.has("description"))
  {
    root.at("description").string();
  }
  const double timeout = root.has("timeout") ? root.at("timeout").number(timeoutRange) : 120;
  Manifest manifest{ path, {} };
  std::set<std::string> names;
  const fs::path folder = fs::path(path).parent_path();
  const std::vector<Checked> cases = root.at("cases").array();
  if (cases.empty())
  {
    root.at("cases").fail("no cases");
  }
  for (const Checked& node : cases)
  {
    manifest.cases.push_back(readCase(node, folder, timeout));
    if (!names.insert(manifest.cases.back().name).second)
    {
      node.at("name").fail("'" + manifest.cases.back().name + "' names another case too");
    }
  }
  return manifest;
}
}
