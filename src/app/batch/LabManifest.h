// A batch manifest: the cases of lablight --batch, each a render compared with its baseline.
#ifndef LabManifest_h
#define LabManifest_h

#include <optional>
#include <string>
#include <vector>

namespace lablight
{
struct BatchCase
{
  std::string name;                 // also the case's folder in the report
  std::string input;                // the scene or model, resolved from the manifest's folder
  std::vector<std::string> options; // lablight options, given before the batch's own
  std::string baseline;             // resolved; need not exist yet
  std::string metric = "vtk";
  std::optional<double> threshold; // none: the metric's default
  std::optional<int> tolerance;    // none: the pixels metric's default
  std::string backend;             // empty: the batch's --backend
  double timeout = 120;            // seconds, then the case is killed
};

struct Manifest
{
  std::string path;
  std::vector<BatchCase> cases;
};

/// Reads and checks the manifest (schema in the README); throws Error (bad input) naming
/// the file and the key path ("tests.json: cases[2].scene: no such file 'lab9.json'").
Manifest loadManifest(const std::string& path);
}

#endif
