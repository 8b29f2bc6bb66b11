#include "LabOpenBeneath.h"

#include <linux/openat2.h>
#include <sys/stat.h>
#include <sys/syscall.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <vector>

namespace lablight::obj
{
namespace
{
// Closes the folders of a walk, keeping errno as the walk left it.
class Folders
{
public:
  ~Folders()
  {
    const int error = errno;
    for (int folder : this->Open)
    {
      ::close(folder);
    }
    errno = error;
  }
  std::vector<int> Open;
};
}

int openBeneath(int root, const std::filesystem::path& relative)
{
  open_how how = {};
  how.flags = O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK; // a FIFO must not block the import
  how.resolve = RESOLVE_BENEATH;
  const long file = ::syscall(SYS_openat2, root, relative.c_str(), &how, sizeof how);
  if (file < 0 && errno == ENOSYS)
  {
    return openBeneathByWalk(root, relative);
  }
  return static_cast<int>(file);
}

int openBeneathByWalk(int root, const std::filesystem::path& relative)
{
  if (relative.is_absolute())
  {
    errno = EXDEV;
    return -1;
  }
  Folders folders; // below root, the innermost last
  const auto here = [&]() { return folders.Open.empty() ? root : folders.Open.back(); };
  const std::filesystem::path name = relative.filename();
  for (const std::filesystem::path& part : relative.parent_path())
  {
    if (part.empty() || part == ".")
    {
      continue;
    }
    if (part == "..")
    {
      if (folders.Open.empty())
      {
        errno = EXDEV;
        return -1;
      }
      ::close(folders.Open.back());
      folders.Open.pop_back();
      continue;
    }
    const int folder = ::openat(here(), part.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    struct stat link = {};
    if (folder < 0 && errno == ENOTDIR && ::fstatat(here(), part.c_str(), &link, AT_SYMLINK_NOFOLLOW) == 0 &&
      S_ISLNK(link.st_mode))
    {
      errno = ELOOP; // O_DIRECTORY answers a link with ENOTDIR
    }
    if (folder < 0)
    {
      return -1;
    }
    folders.Open.push_back(folder);
  }
  if (name.empty() || name == "." || name == "..")
  {
    errno = EISDIR;
    return -1;
  }
  return ::openat(here(), name.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
}
}
