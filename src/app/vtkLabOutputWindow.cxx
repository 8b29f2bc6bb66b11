#include "vtkLabOutputWindow.h"

#include "LabVtkMessages.h"

#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>

#include <iostream>
#include <string>

vtkStandardNewMacro(vtkLabOutputWindow);

std::string vtkLabOutputWindow::OneLine(const std::string& text)
{
  return lablight::vtkMessageLine(text);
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
