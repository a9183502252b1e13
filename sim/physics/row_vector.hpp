#pragma once
// The arrays a step walks row by row (the particles' state, the contact lists), in memory that
// starts on a cache line. With the 16-byte alignment of the default allocator, the vector loops
// loaded across line boundaries, and the line at the split between two threads' blocks of rows
// held rows of both, which each wrote every step: that line then passed between the cores.
// Aligned, and with the step's blocks split at multiples of kRowsPerLine (work_share.hpp), two
// threads' kernels and kicks write no line of the particle arrays in common (the contact arrays
// still meet mid-line, at the first contact of a block's first row; the rebuild's even passes
// and the EPSD gather split rows anywhere). What it gained: docs/PERFORMANCE.md, "Optimisations
// tried".
#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

namespace sandpile {

inline constexpr std::size_t kCacheLine = 64;
// Rows that fill whole cache lines of the arrays of doubles and of Vec3 (the ones a step writes):
// where two threads' blocks of rows meet at a multiple of it, they write no line in common.
inline constexpr std::int64_t kRowsPerLine = 8;

template <class T>
struct CacheLineAllocator {
  using value_type = T;
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{kCacheLine}));
  }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, std::align_val_t{kCacheLine}); }
  template <class U>
  bool operator==(const CacheLineAllocator<U>&) const noexcept {
    return true;
  }
};

template <class T>
using RowVector = std::vector<T, CacheLineAllocator<T>>;

}  // namespace sandpile
