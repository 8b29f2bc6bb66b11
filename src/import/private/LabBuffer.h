// A std::vector whose resize leaves new elements uninitialised, so that threads can
// fill its parts without one thread first zeroing (and faulting in) all of it; large
// ones lie in huge pages.
#ifndef LabBuffer_h
#define LabBuffer_h

#include "LabHugePages.h"

#include <cstdlib>
#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace lablight
{
template <typename T>
struct UninitialisedAllocator : std::allocator<T>
{
  template <typename U>
  struct rebind
  {
    using other = UninitialisedAllocator<U>;
  };

  UninitialisedAllocator() = default;
  template <typename U>
  UninitialisedAllocator(const UninitialisedAllocator<U>&) noexcept
  {
  }

  T* allocate(std::size_t n)
  {
    return inHugePages(n * sizeof(T)) ? static_cast<T*>(allocateHugePages(n * sizeof(T)))
                                      : std::allocator<T>::allocate(n);
  }
  void deallocate(T* at, std::size_t n)
  {
    if (inHugePages(n * sizeof(T)))
    {
      std::free(at);
    }
    else
    {
      std::allocator<T>::deallocate(at, n);
    }
  }

  template <typename U>
  void construct(U* at) noexcept
  {
    ::new (static_cast<void*>(at)) U;
  }
  template <typename U, typename... Args>
  void construct(U* at, Args&&... args)
  {
    ::new (static_cast<void*>(at)) U(std::forward<Args>(args)...);
  }
};

template <typename T>
using Buffer = std::vector<T, UninitialisedAllocator<T>>;
}

#endif
