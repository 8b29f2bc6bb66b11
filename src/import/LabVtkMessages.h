// VTK's error and warning texts as one line each, and kept while a file is read instead of
// printed: VTK's importers report bad files through vtkOutputWindow, not return values.
#ifndef LabVtkMessages_h
#define LabVtkMessages_h

#include "LabLightImportModule.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkOutputWindow;

namespace lablight
{
/// VTK's message as one line: "vtkClass: what" of "ERROR: In file.cxx, line 12\nvtkClass
/// (0x55...): what", "what" of a generic one.
LABLIGHTIMPORT_EXPORT std::string vtkMessageLine(const std::string& text);

/// While it lives, VTK's errors and warnings go to its lists (one line each), not to the
/// output window it replaced, which comes back when it ends.
class LABLIGHTIMPORT_EXPORT CapturedVtkMessages
{
public:
  CapturedVtkMessages();
  ~CapturedVtkMessages();
  CapturedVtkMessages(const CapturedVtkMessages&) = delete;
  CapturedVtkMessages& operator=(const CapturedVtkMessages&) = delete;

  const std::vector<std::string>& errors() const { return this->Errors; }
  const std::vector<std::string>& warnings() const { return this->Warnings; }

private:
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
  vtkSmartPointer<vtkOutputWindow> Previous;
  vtkSmartPointer<vtkOutputWindow> Window;
};
}

#endif
