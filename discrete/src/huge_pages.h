#pragma once
// Allocator for the big node arenas: blocks of 4 MiB and more are 2 MiB aligned and marked
// MADV_HUGEPAGE, so that a tree of hundreds of megabytes costs few TLB misses and page faults
// (the searches walk it at random). Smaller blocks come from malloc. Private to discrete/.

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace sensepath::discrete {

template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}

  static constexpr size_t kHuge = size_t{2} << 20;

  T* allocate(size_t n) {
    const size_t bytes = n * sizeof(T);
    void* p = nullptr;
    if (bytes >= 2 * kHuge) {
      const size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
      p = std::aligned_alloc(kHuge, rounded);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
      static const bool off = std::getenv("SENSEPATH_NO_HUGEPAGES") != nullptr;
      if (p && !off) madvise(p, rounded, MADV_HUGEPAGE);
#endif
    } else {
      p = std::malloc(bytes ? bytes : 1);
    }
    if (!p) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, size_t) { std::free(p); }

  template <class U>
  bool operator==(const HugePageAllocator<U>&) const { return true; }
};

/// An array that grows by fixed chunks of 2^kShift elements: growing never copies or moves an
/// element (so references stay valid) and never touches memory twice, unlike a doubling
/// vector. Elements must be trivially copyable; new slots are not initialised.
template <class T, int kShift = 17>
class ChunkedArray {
 public:
  static constexpr size_t kChunk = size_t{1} << kShift;
  ChunkedArray() = default;
  ChunkedArray(const ChunkedArray&) = delete;
  ChunkedArray& operator=(const ChunkedArray&) = delete;
  ~ChunkedArray() { Release(); }

  T& operator[](size_t i) { return chunks_[i >> kShift][i & (kChunk - 1)]; }
  const T& operator[](size_t i) const { return chunks_[i >> kShift][i & (kChunk - 1)]; }
  size_t size() const { return size_; }
  size_t capacity() const { return chunks_.size() * kChunk; }
  /// Appends one slot and returns its index.
  size_t Grow() {
    if (size_ == capacity()) chunks_.push_back(alloc_.allocate(kChunk));
    return size_++;
  }
  void Clear() { size_ = 0; }
  void Release() {
    for (T* c : chunks_) alloc_.deallocate(c, kChunk);
    chunks_.clear();
    size_ = 0;
  }

 private:
  HugePageAllocator<T> alloc_;
  std::vector<T*> chunks_;
  size_t size_ = 0;
};

}  // namespace sensepath::discrete
