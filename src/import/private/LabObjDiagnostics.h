// What reading an OBJ or MTL file found wrong: one error that stops the import, warnings
// that do not, and details shown only with verbose logging. Every line names the file.
#ifndef LabObjDiagnostics_h
#define LabObjDiagnostics_h

#include <string>
#include <vector>

namespace lablight::obj
{
class Diagnostics
{
public:
  /// `file` is how lines name the file (its name without the folder).
  void setFile(std::string file) { this->File = std::move(file); }
  const std::string& file() const { return this->File; }

  /// line 0: the message is about the whole file.
  void error(long line, const std::string& what);
  void warning(long line, const std::string& what);
  void detail(long line, const std::string& what);

  /// Adds another file's warnings and details, as they are.
  void absorb(const Diagnostics& other);
  /// Adds what a later part of the same file found, as if reported here.
  void append(const Diagnostics& later);

  bool failed() const { return !this->Error.empty(); }
  const std::string& errorLine() const { return this->Error; }
  /// The warnings, the last one saying how many more were left out.
  std::vector<std::string> warnings() const;
  const std::vector<std::string>& details() const { return this->Details; }

private:
  std::string prefixed(long line, const std::string& what) const;

  std::string File;
  std::string Error;
  std::vector<std::string> Warnings;
  std::vector<std::string> Details;
  long LeftOut = 0;
};
}

#endif
