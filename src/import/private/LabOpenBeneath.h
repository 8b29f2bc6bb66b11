// Opening a map's file inside the texture root in one step, so that no folder can be swapped
// for a symbolic link between a check and the open.
#ifndef LabOpenBeneath_h
#define LabOpenBeneath_h

#include <filesystem>

namespace lablight::obj
{
/// Opens `relative` for reading beneath the folder open as `root` (openat2's RESOLVE_BENEATH:
/// no `..`, absolute path or symbolic link may lead out of it, nor any absolute link at all);
/// where the kernel has no openat2 (before Linux 5.6), by openBeneathByWalk. The descriptor,
/// or -1 with errno set: EXDEV or ELOOP where the path would leave the root.
int openBeneath(int root, const std::filesystem::path& relative);

/// The same by a walk, one component at a time with O_NOFOLLOW: every symbolic link is
/// refused (ELOOP), and `..` may not climb above `root` (EXDEV).
int openBeneathByWalk(int root, const std::filesystem::path& relative);
}

#endif
