// glibc's malloc on transparent huge pages. Reading a large file makes hundreds of MB of
// arrays, and with 4 KiB pages the first touch of each is a page fault: on the 1M-cell
// benchmark half of lablight's user time. glibc takes this setting (the GLIBC_TUNABLES
// glibc.malloc.hugetlb=1) only when a process starts, so lablight starts itself again
// with it for large inputs.
#ifndef LabHugePageMalloc_h
#define LabHugePageMalloc_h

#include <cstdint>

namespace lablight
{
/// Inputs at least this large are worth the restart (about 50 ms of dynamic linking).
constexpr std::uintmax_t hugePagesInputBytes = std::uintmax_t(4) << 20;

/// Adds glibc.malloc.hugetlb=1 to GLIBC_TUNABLES for the processes this one starts, unless
/// it names a hugetlb setting already or the kernel's transparent huge pages are not
/// "madvise" (with "always" malloc has them anyway, with "never" never); returns whether
/// it did.
bool askHugePagesForChildren();

/// Starts this program again on huge pages when askHugePagesForChildren says so; returns
/// only when it does not, or cannot (the run goes on as it is).
void restartOnHugePages(char** argv);
}

#endif
