// The object and group names of an OBJ file, as vtkLabOBJImporter::GetParts() gives them.
#ifndef LabObjPart_h
#define LabObjPart_h

#include <string>

namespace lablight::obj
{
/// A distinct (o, g) pair of names, in the order the file first uses it.
struct Part
{
  std::string object;
  std::string group;
};
}

#endif
