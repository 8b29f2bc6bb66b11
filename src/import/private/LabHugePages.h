// Large arrays in transparent huge pages: one page fault per 2 MiB, not per 4 KiB (page
// faults, expensive in a VM, were a fifth of a large import).
#ifndef LabHugePages_h
#define LabHugePages_h

#include <vtkAOSDataArrayTemplate.h>

#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>

namespace lablight
{
constexpr std::size_t hugePage = 2 << 20;

/// Whether an array of `bytes` goes in huge pages (smaller ones stay with the allocator).
inline bool inHugePages(std::size_t bytes)
{
  return bytes >= hugePage;
}

/// Uninitialised memory for `bytes`, in huge pages where the system gives them; std::free
/// releases it. Throws std::bad_alloc.
inline void* allocateHugePages(std::size_t bytes)
{
  const std::size_t rounded = (bytes + hugePage - 1) / hugePage * hugePage; // aligned_alloc's rule
  void* memory = std::aligned_alloc(hugePage, rounded);
  if (!memory)
  {
    throw std::bad_alloc();
  }
  // Only advice: without it, 4 KiB pages. Up to the nearest whole huge page: a last one
  // less than half used stays in 4 KiB pages (4.02 MB of texture coordinates took 6 MiB).
  madvise(memory, (bytes + hugePage / 2) / hugePage * hugePage, MADV_HUGEPAGE);
  return memory;
}

/// A scratch buffer of its own mapping, in huge pages: not from the allocator, since
/// glibc, once such a block is freed, keeps every smaller later block in its heap (its
/// mmap threshold rises), which raised the import's peak by 6 MiB.
class ScratchBuffer
{
public:
  explicit ScratchBuffer(std::size_t bytes)
    : Size(bytes)
  {
    void* memory = bytes ? mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0) : nullptr;
    if (memory == MAP_FAILED)
    {
      throw std::bad_alloc();
    }
    this->Data = static_cast<char*>(memory);
    if (bytes)
    {
      madvise(memory, bytes, MADV_HUGEPAGE);
    }
  }
  ~ScratchBuffer()
  {
    if (this->Data)
    {
      munmap(this->Data, this->Size);
    }
  }
  ScratchBuffer(const ScratchBuffer&) = delete;
  ScratchBuffer& operator=(const ScratchBuffer&) = delete;

  char* data() const { return this->Data; }
  std::size_t size() const { return this->Size; }

private:
  char* Data = nullptr;
  std::size_t Size;
};

/// Gives a VTK array (its components already set) `values` uninitialised values.
template <typename Array>
void setNumberOfValues(Array* array, vtkIdType values)
{
  using Value = typename Array::ValueType;
  const std::size_t bytes = static_cast<std::size_t>(values) * sizeof(Value);
  if (inHugePages(bytes))
  {
    array->SetArray(static_cast<Value*>(allocateHugePages(bytes)), values, 0, Array::VTK_DATA_ARRAY_FREE);
  }
  else
  {
    array->SetNumberOfValues(values);
  }
}
}

#endif
