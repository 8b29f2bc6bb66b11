#include "LabVtkMessages.h"

#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

#include <sstream>

namespace lablight
{
namespace
{
class CapturingWindow : public vtkOutputWindow
{
public:
  static CapturingWindow* New();
  vtkTypeMacro(CapturingWindow, vtkOutputWindow);

  std::vector<std::string>* Errors = nullptr;
  std::vector<std::string>* Warnings = nullptr;

  void DisplayText(const char* text) override
  {
    const std::string line = vtkMessageLine(text ? text : "");
    switch (this->GetCurrentMessageType())
    {
      case MESSAGE_TYPE_ERROR:
        this->Errors->push_back(line);
        break;
      case MESSAGE_TYPE_WARNING:
      case MESSAGE_TYPE_GENERIC_WARNING:
        this->Warnings->push_back(line);
        break;
      default:
        break;
    }
  }
};
vtkStandardNewMacro(CapturingWindow);
}

std::string vtkMessageLine(const std::string& text)
{
  std::istringstream lines(text);
  std::string first;
  std::string where;
  for (std::string line; std::getline(lines, line);)
  {
    const size_t object = line.find(" (0x");
    const size_t colon = line.find("): ");
    if (object != std::string::npos && colon != std::string::npos && object < colon)
    {
      return line.substr(0, object) + ": " + line.substr(colon + 3);
    }
    const bool blank = line.find_first_not_of(" \t") == std::string::npos;
    const bool location = line.find(": In ") != std::string::npos && line.find(", line ") != std::string::npos;
    if (first.empty() && !blank)
    {
      (location && where.empty() ? where : first) = line;
    }
  }
  return first.empty() ? where : first;
}

CapturedVtkMessages::CapturedVtkMessages()
  : Previous(vtkOutputWindow::GetInstance())
{
  auto window = vtkSmartPointer<CapturingWindow>::New();
  window->Errors = &this->Errors;
  window->Warnings = &this->Warnings;
  this->Window = window;
  vtkOutputWindow::SetInstance(window);
}

CapturedVtkMessages::~CapturedVtkMessages()
{
  vtkOutputWindow::SetInstance(this->Previous);
}
}
