// What an import produced, counted the way the importer tests state their expectations.
#ifndef LabImportSummary_h
#define LabImportSummary_h

#include "vtkLabOBJImporter.h"

#include <string>

class vtkPolyData;
class vtkProperty;

namespace labtest
{
struct ImportSummary
{
  size_t actors = 0;
  long triangles = 0;
  long lines = 0;      // line cells (each `l` is one polyline)
  long vertices = 0;   // vertex cells (each index of a `p`)
  size_t textures = 0; // distinct vtkTexture objects on the properties
};

ImportSummary summarize(vtkLabOBJImporter* importer);

/// Imports `file` (a fresh importer, no window): the importer, for further checks.
vtkSmartPointer<vtkLabOBJImporter> import(const std::string& file);

vtkPolyData* meshOf(vtkLabOBJImporter* importer, size_t actor);
vtkProperty* propertyOf(vtkLabOBJImporter* importer, size_t actor);

/// All warnings on one line each, to show in a failed expectation.
std::string joined(const std::vector<std::string>& lines);
}

#endif
