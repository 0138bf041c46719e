// An allocator for a frame's large per-pixel buffers that asks the kernel for 2 MB pages.
//
// Why: a fresh buffer costs a page fault per page on first touch, and with 4 KB pages the
// faults of a 1280x720 frame's sums (about 150 MB) took 0.3 s on the virtual machines
// this renders on, as long as tracing 8 samples per pixel, in every frame of a sequence
// (glibc returns blocks that large to the kernel when they are freed). With 2 MB pages
// there are 512 times fewer faults. Where the kernel has no transparent huge pages, or
// has them "never", madvise changes nothing and this is plain mmap.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <new>
#include <vector>

namespace walk::rt {

inline constexpr std::size_t kHugePage = std::size_t(2) << 20;

// Blocks of at least one huge page are mapped whole pages at a time; smaller ones come
// from operator new as usual.
template <class T>
struct HugePageAllocator {
  using value_type = T;

  HugePageAllocator() = default;
  template <class U>
  explicit HugePageAllocator(const HugePageAllocator<U>& /*other*/) {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHugePage) return static_cast<T*>(::operator new(bytes));
    void* p = mmap(nullptr, mapped_size(bytes), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS,
                   -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    madvise(p, mapped_size(bytes), MADV_HUGEPAGE);  // advice: failure is harmless
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHugePage) {
      ::operator delete(p);
    } else {
      munmap(p, mapped_size(bytes));
    }
  }

  friend bool operator==(const HugePageAllocator&, const HugePageAllocator&) { return true; }

 private:
  static std::size_t mapped_size(std::size_t bytes) {
    return (bytes + kHugePage - 1) / kHugePage * kHugePage;
  }
};

// A frame's per-pixel buffers.
template <class T>
using PixelBuffer = std::vector<T, HugePageAllocator<T>>;

}  // namespace walk::rt
