#pragma once
// Counting every heap allocation of the process, for the tests that check the real-time path
// never allocates. It replaces malloc, calloc, realloc, free and the global operator
// new/delete (Eigen allocates with std::malloc, not operator new, so counting operator new
// alone would miss the likeliest source), forwarding to glibc's __libc_* entry points.
//
// It defines global functions: include it from exactly one source file of a test
// executable, and give that test an executable of its own. Under AddressSanitizer, which
// owns the allocator, nothing is replaced and kCountingAllocations is false.

#include <atomic>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define POISE_COUNT_ALLOCATIONS 0  // the sanitizer owns malloc; counting is skipped
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define POISE_COUNT_ALLOCATIONS 0
#else
#define POISE_COUNT_ALLOCATIONS 1
#endif
#else
#define POISE_COUNT_ALLOCATIONS 1
#endif

// To find a counted allocation: gdb -ex 'break PoiseCountedAllocation' -ex run <this test>,
// then bt.
extern "C" __attribute__((noinline)) void PoiseCountedAllocation() { asm volatile(""); }

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
[[maybe_unused]] void Count() {
  if (g_counting.load(std::memory_order_relaxed)) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    PoiseCountedAllocation();
  }
}
}  // namespace

#if POISE_COUNT_ALLOCATIONS
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) noexcept {
  Count();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  Count();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  Count();
  return __libc_realloc(p, size);
}
void free(void* p) noexcept { __libc_free(p); }
}  // extern "C"

namespace {
void* CountedNew(std::size_t size) {
  Count();
  void* p = __libc_malloc(size == 0 ? 1 : size);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* CountedAlignedNew(std::size_t size, std::align_val_t align) {
  Count();
  void* p = nullptr;
  if (posix_memalign(&p, static_cast<std::size_t>(align), size == 0 ? 1 : size) != 0) {
    throw std::bad_alloc();
  }
  return p;
}
}  // namespace

void* operator new(std::size_t size) { return CountedNew(size); }
void* operator new[](std::size_t size) { return CountedNew(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  Count();
  return __libc_malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  Count();
  return __libc_malloc(size == 0 ? 1 : size);
}
void* operator new(std::size_t size, std::align_val_t a) { return CountedAlignedNew(size, a); }
void* operator new[](std::size_t size, std::align_val_t a) { return CountedAlignedNew(size, a); }
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }
#endif  // POISE_COUNT_ALLOCATIONS

namespace poise::testing {

// Counts heap allocations between construction and Stop().
class AllocationCounter {
 public:
  AllocationCounter() {
    g_allocations = 0;
    g_counting = true;
  }
  ~AllocationCounter() { g_counting = false; }
  long Stop() {
    g_counting = false;
    return g_allocations.load();
  }
};

inline constexpr bool kCountingAllocations = POISE_COUNT_ALLOCATIONS != 0;
inline constexpr const char* kNotCounted = "allocations are not counted under a sanitizer";

}  // namespace poise::testing
