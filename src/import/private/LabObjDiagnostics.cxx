#include "LabObjDiagnostics.h"

namespace lablight::obj
{
namespace
{
// A broken file can have a problem on every line; the first few say enough.
constexpr size_t maximumKept = 20;
}

std::string Diagnostics::prefixed(long line, const std::string& what) const
{
  return line > 0 ? this->File + ": line " + std::to_string(line) + ": " + what : this->File + ": " + what;
}

void Diagnostics::error(long line, const std::string& what)
{
  if (this->Error.empty())
  {
    this->Error = this->prefixed(line, what);
  }
}

void Diagnostics::warning(long line, const std::string& what)
{
  if (this->Warnings.size() < maximumKept)
  {
    this->Warnings.push_back(this->prefixed(line, what));
  }
  else
  {
    ++this->LeftOut;
  }
}

void Diagnostics::detail(long line, const std::string& what)
{
  if (this->Details.size() < maximumKept)
  {
    this->Details.push_back(this->prefixed(line, what));
  }
}

void Diagnostics::absorb(const Diagnostics& other)
{
  for (const std::string& line : other.warnings())
  {
    this->Warnings.push_back(line);
  }
  this->Details.insert(this->Details.end(), other.Details.begin(), other.Details.end());
}

void Diagnostics::append(const Diagnostics& later)
{
  for (const std::string& line : later.Warnings)
  {
    this->Warnings.size() < maximumKept ? this->Warnings.push_back(line) : void(++this->LeftOut);
  }
  this->LeftOut += later.LeftOut;
  for (const std::string& line : later.Details)
  {
    if (this->Details.size() < maximumKept)
    {
      this->Details.push_back(line);
    }
  }
}

std::vector<std::string> Diagnostics::warnings() const
{
  std::vector<std::string> all = this->Warnings;
  if (this->LeftOut > 0)
  {
    all.push_back(this->File + ": " + std::to_string(this->LeftOut) + " more warnings left out");
  }
  return all;
}
}
