// A std::allocator for per-face arrays of tens of megabytes (the segmentation's moments): on
// Linux, a block of at least one huge page is aligned to it and
// marked MADV_HUGEPAGE, so the kernel may back it with 2 MiB pages where transparent huge
// pages are in "madvise" mode (Debian's default). First touch of fresh memory then costs one
// fault per 2 MiB instead of one per 4 KiB: measured on the 2-core development VM, writing
// 200 MB of fresh 4 KiB pages took 620 ms and of huge pages 20 ms, which at 100k faces
// (38 MB of moments) was a quarter of the segmentation's time. Where huge pages are not
// available the hint is ignored and the memory behaves as from std::allocator.
// Linux madvise(2); the kernel's transparent hugepage documentation (admin-guide/mm/transhuge).
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace quadgrasp {

/// Size of a transparent huge page on x86-64 and most arm64 kernels, bytes.
inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

template <typename T>
struct LargeBufferAllocator {
  using value_type = T;

  LargeBufferAllocator() = default;
  template <typename U>
  constexpr LargeBufferAllocator(const LargeBufferAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHugePageBytes) return static_cast<T*>(::operator new(bytes, align()));
    // aligned_alloc wants a multiple of the alignment.
    const std::size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
    void* p = std::aligned_alloc(kHugePageBytes, rounded);
    if (p == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    // A hint: failure (no THP support) leaves ordinary pages, which is correct, only slower.
    (void)::madvise(p, rounded, MADV_HUGEPAGE);
#endif
    return static_cast<T*>(p);
  }

  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < kHugePageBytes) {
      ::operator delete(p, align());
      return;
    }
    std::free(p);
  }

  template <typename U>
  friend constexpr bool operator==(const LargeBufferAllocator&,
                                   const LargeBufferAllocator<U>&) noexcept {
    return true;
  }

 private:
  static constexpr std::align_val_t align() {
    return std::align_val_t{alignof(T) > alignof(std::max_align_t) ? alignof(T)
                                                                   : alignof(std::max_align_t)};
  }
};

}  // namespace quadgrasp
