#include "LabHugePageMalloc.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>

namespace lablight
{
bool askHugePagesForChildren()
{
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  const std::string given = tunables ? tunables : "";
  if (given.find("glibc.malloc.hugetlb") != std::string::npos)
  {
    return false;
  }
  std::string mode;
  std::getline(std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"), mode);
  if (mode.find("[madvise]") == std::string::npos)
  {
    return false;
  }
  const std::string asked = (given.empty() ? "" : given + ":") + "glibc.malloc.hugetlb=1";
  setenv("GLIBC_TUNABLES", asked.c_str(), 1);
  return true;
}

void restartOnHugePages(char** argv)
{
  if (askHugePagesForChildren())
  {
    execv("/proc/self/exe", argv); // a restarted process finds the setting given and goes on
  }
}
}
