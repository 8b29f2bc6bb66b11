// A std::vector whose resize leaves new elements uninitialised, so that threads can
// fill its parts without one thread first zeroing (and faulting in) all of it.
#ifndef LabBuffer_h
#define LabBuffer_h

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
