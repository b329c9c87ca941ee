#pragma once
// The allocator of Image's pixels: a frame is megabytes of fresh memory, and the first
// touch of each 4 KiB page of it is what costs, not the writing. On a virtual machine
// (the guest's page tables shadowed by the host) a page can cost about 10 us on first
// touch even when prefaulted, so a frame fills many times faster on 2 MiB huge pages
// (docs/benchmarks.md#figures-the-code-relies-on). Transparent huge pages need the
// buffer to cover whole 2 MiB-aligned blocks, which malloc's mappings never do (their
// header comes first), so buffers of 2 MiB and more are mapped here: rounded up to
// whole 2 MiB blocks, aligned to them, and marked MADV_HUGEPAGE. Smaller ones, and
// systems without mmap, use the ordinary allocator. Only speed depends on this, never
// the pixels (fresh mappings are zero, as vector's value-initialisation makes them anyway).
//
// Header-only: the GL provider plugins build Images without linking dvp_image.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

// AddressSanitizer puts red zones around heap blocks only: in sanitizer (and fuzzing)
// builds every buffer comes from the ordinary allocator, so an overrun is still caught.
#if defined(__SANITIZE_ADDRESS__)
#define DVP_PIXELS_ON_HUGE_PAGES 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DVP_PIXELS_ON_HUGE_PAGES 0
#endif
#endif
#if !defined(DVP_PIXELS_ON_HUGE_PAGES) && defined(__linux__) && defined(MADV_HUGEPAGE)
#define DVP_PIXELS_ON_HUGE_PAGES 1
#elif !defined(DVP_PIXELS_ON_HUGE_PAGES)
#define DVP_PIXELS_ON_HUGE_PAGES 0
#endif

namespace dvp::image {

namespace pixel_memory {

inline constexpr std::size_t kHugePage = std::size_t{2} << 20;

inline bool mapped(std::size_t bytes) {
#if DVP_PIXELS_ON_HUGE_PAGES
  return bytes >= kHugePage;
#else
  (void)bytes;
  return false;
#endif
}

inline std::size_t mapped_length(std::size_t bytes) {
  return (bytes + kHugePage - 1) & ~(kHugePage - 1);
}

#if DVP_PIXELS_ON_HUGE_PAGES
// `bytes` rounded up to whole huge pages, at a huge-page boundary: map one huge page
// more than that and unmap what lies outside the aligned part.
inline void* map(std::size_t bytes) {
  const std::size_t length = mapped_length(bytes);
  if (length < bytes || length > std::numeric_limits<std::size_t>::max() - kHugePage)
    throw std::bad_alloc();
  void* raw = ::mmap(nullptr, length + kHugePage, PROT_READ | PROT_WRITE,
                     MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const auto begin = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (begin + kHugePage - 1) & ~(std::uintptr_t{kHugePage} - 1);
  if (aligned > begin) (void)::munmap(raw, aligned - begin);
  const std::uintptr_t tail = aligned + length, end = begin + length + kHugePage;
  if (end > tail) (void)::munmap(reinterpret_cast<void*>(tail), end - tail);
  // Advice only: where transparent huge pages are off the buffer is ordinary memory.
  (void)::madvise(reinterpret_cast<void*>(aligned), length, MADV_HUGEPAGE);
  return reinterpret_cast<void*>(aligned);
}

inline void unmap(void* p, std::size_t bytes) noexcept { (void)::munmap(p, mapped_length(bytes)); }
#endif

}  // namespace pixel_memory

template <class T>
struct PixelAllocator {
  using value_type = T;

  PixelAllocator() = default;
  template <class U>
  PixelAllocator(const PixelAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > std::numeric_limits<std::size_t>::max() / sizeof(T)) throw std::bad_array_new_length();
#if DVP_PIXELS_ON_HUGE_PAGES
    if (pixel_memory::mapped(n * sizeof(T)))
      return static_cast<T*>(pixel_memory::map(n * sizeof(T)));
#endif
    return std::allocator<T>{}.allocate(n);
  }

  void deallocate(T* p, std::size_t n) noexcept {
#if DVP_PIXELS_ON_HUGE_PAGES
    if (pixel_memory::mapped(n * sizeof(T))) {
      pixel_memory::unmap(p, n * sizeof(T));
      return;
    }
#endif
    std::allocator<T>{}.deallocate(p, n);
  }

  // Stateless: memory from one allocator can be freed by any other.
  friend bool operator==(const PixelAllocator&, const PixelAllocator&) noexcept { return true; }
};

}  // namespace dvp::image
