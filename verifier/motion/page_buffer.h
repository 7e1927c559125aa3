#pragma once
// Storage for the per-map arrays (clearance values, passable cells): allocated in transparent
// huge pages where the kernel offers them, and not zeroed first. Internal to verifier/motion.
//
// Why: the first goto on each new SLAM map builds about 20 MB of these arrays. On a virtual
// machine a 4 KiB page fault costs microseconds, and the faults alone were a third of that
// goto's time; with 2 MiB pages there are a handful. The arrays are written in full before they
// are read, so the zeroing std::vector does by default is skipped as well (construct() below
// default-initialises). Outside Linux this is the plain allocator.

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace rcl::verifier::motion {

template <class T> struct PageAllocator {
  using value_type = T;
  PageAllocator() = default;
  template <class U> PageAllocator(const PageAllocator<U>& /*other*/) {}

  static constexpr std::size_t kHugePage = std::size_t{2} << 20;

  static bool huge(std::size_t n) { return n * sizeof(T) >= 2 * kHugePage; }

  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) {
      throw std::bad_array_new_length();
    }
    if (!huge(n)) {
      return std::allocator<T>().allocate(n);
    }
    const std::size_t bytes = (n * sizeof(T) + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, bytes);
    if (p == nullptr) {
      throw std::bad_alloc();
    }
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    ::madvise(p, bytes, MADV_HUGEPAGE); // advice only: without THP the pages stay small
#endif
    return static_cast<T*>(p);
  }

  void deallocate(T* p, std::size_t n) {
    if (huge(n)) {
      std::free(p);
    } else {
      std::allocator<T>().deallocate(p, n);
    }
  }

  // Default-initialise: resize() leaves trivial values unwritten instead of zeroing them.
  template <class U> void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args> void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }

  template <class U> bool operator==(const PageAllocator<U>& /*other*/) const {
    return true;
  }
  template <class U> bool operator!=(const PageAllocator<U>& /*other*/) const {
    return false;
  }
};

template <class T> using PageVector = std::vector<T, PageAllocator<T>>;

} // namespace rcl::verifier::motion
