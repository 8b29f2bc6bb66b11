#include "vtkLabOutputWindow.h"

#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>

#include <iostream>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkLabOutputWindow);

// VTK writes "ERROR: In file.cxx, line 12\nvtkClass (0x55...): what\n\n": keep "vtkClass: what";
// of a generic message ("Generic Warning: In file.cxx, line 12\nwhat"), "what".
std::string vtkLabOutputWindow::OneLine(const std::string& text)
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

void vtkLabOutputWindow::Install(bool verbose)
{
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF); // its coloured lines repeat ours
  vtkNew<vtkLabOutputWindow> window;
  window->SetVerbose(verbose);
  vtkOutputWindow::SetInstance(window);
}

void vtkLabOutputWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Verbose: " << (this->Verbose ? "On" : "Off") << "\n";
  os << indent << "Capture: " << (this->Capture ? "On" : "Off") << "\n";
}

void vtkLabOutputWindow::DisplayText(const char* text)
{
  const std::string message = text ? text : "";
  switch (this->GetCurrentMessageType())
  {
    case MESSAGE_TYPE_ERROR:
      if (this->Capture)
      {
        this->Capture->push_back(OneLine(message));
        break;
      }
      std::cerr << "lablight: VTK error: " << (this->Verbose ? message : OneLine(message) + "\n");
      break;
    case MESSAGE_TYPE_WARNING:
    case MESSAGE_TYPE_GENERIC_WARNING:
      if (this->CaptureWarnings)
      {
        this->CaptureWarnings->push_back(OneLine(message));
      }
      if (this->Verbose)
      {
        std::cerr << "lablight: VTK warning: " << OneLine(message) << "\n";
      }
      break;
    default:
      if (this->Verbose)
      {
        std::cerr << message;
      }
  }
}
