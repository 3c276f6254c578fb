// Proves that a warmed-up control cycle (J_e, then one velocity solve) touches the heap not at
// all, so it can run in a real-time loop. The program replaces the global allocation functions
// with counting ones, which is why it is an executable of its own.
//
// Two layers are counted. Every form of operator new catches std::string, std::vector and
// friends. Eigen, however, allocates its dynamic matrices with std::malloc, not operator new,
// so on glibc the malloc family is replaced too, forwarding to glibc's own __libc_* entry
// points. Under AddressSanitizer the sanitizer owns malloc, so only operator new is counted
// there and the check that needs the malloc layer is skipped.

#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/Core>

#include "allocation_counter.h"

#if defined(__SANITIZE_ADDRESS__)
#define REDLAB_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define REDLAB_ASAN 1
#endif
#endif

#if defined(__GLIBC__) && !defined(REDLAB_ASAN)
#define REDLAB_COUNT_MALLOC 1
#endif

namespace {

// Counting is switched on only around the measured loop, so GoogleTest's own allocations and
// the warm-up do not count.
std::atomic<bool> countingEnabled{false};
std::atomic<long> operatorNewCalls{0};
std::atomic<long> mallocCalls{0};

void noteOperatorNew() {
  if (countingEnabled.load(std::memory_order_relaxed))
    operatorNewCalls.fetch_add(1, std::memory_order_relaxed);
}

void noteMalloc() {
  if (countingEnabled.load(std::memory_order_relaxed))
    mallocCalls.fetch_add(1, std::memory_order_relaxed);
}

void* allocateOrNull(std::size_t size) {
  noteOperatorNew();
  return std::malloc(size == 0 ? 1 : size);
}

void* allocateOrThrow(std::size_t size) {
  if (void* memory = allocateOrNull(size))
    return memory;
  throw std::bad_alloc();
}

void* allocateAlignedOrNull(std::size_t size, std::align_val_t alignment) {
  noteOperatorNew();
  const auto align = static_cast<std::size_t>(alignment);
  // aligned_alloc wants the size to be a multiple of the alignment.
  const std::size_t rounded = (size + align - 1) / align * align;
  return std::aligned_alloc(align, rounded == 0 ? align : rounded);
}

void* allocateAlignedOrThrow(std::size_t size, std::align_val_t alignment) {
  if (void* memory = allocateAlignedOrNull(size, alignment))
    return memory;
  throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t size) {
  return allocateOrThrow(size);
}
void* operator new[](std::size_t size) {
  return allocateOrThrow(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return allocateOrNull(size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return allocateOrNull(size);
}
void* operator new(std::size_t size, std::align_val_t alignment) {
  return allocateAlignedOrThrow(size, alignment);
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  return allocateAlignedOrThrow(size, alignment);
}
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return allocateAlignedOrNull(size, alignment);
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return allocateAlignedOrNull(size, alignment);
}

void operator delete(void* memory) noexcept {
  std::free(memory);
}
void operator delete[](void* memory) noexcept {
  std::free(memory);
}
void operator delete(void* memory, std::size_t) noexcept {
  std::free(memory);
}
void operator delete[](void* memory, std::size_t) noexcept {
  std::free(memory);
}
void operator delete(void* memory, const std::nothrow_t&) noexcept {
  std::free(memory);
}
void operator delete[](void* memory, const std::nothrow_t&) noexcept {
  std::free(memory);
}
void operator delete(void* memory, std::align_val_t) noexcept {
  std::free(memory);
}
void operator delete[](void* memory, std::align_val_t) noexcept {
  std::free(memory);
}
void operator delete(void* memory, std::size_t, std::align_val_t) noexcept {
  std::free(memory);
}
void operator delete[](void* memory, std::size_t, std::align_val_t) noexcept {
  std::free(memory);
}
void operator delete(void* memory, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(memory);
}
void operator delete[](void* memory, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(memory);
}

#ifdef REDLAB_COUNT_MALLOC
// glibc documents replacing malloc by defining these functions in the program; forwarding to
// its __libc_* entry points keeps one heap, so memory may cross between the two layers freely.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* memory, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* memory);

void* malloc(std::size_t size) noexcept {
  noteMalloc();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  noteMalloc();
  return __libc_calloc(count, size);
}
void* realloc(void* memory, std::size_t size) noexcept {
  noteMalloc();
  return __libc_realloc(memory, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  noteMalloc();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  noteMalloc();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** memory, std::size_t alignment, std::size_t size) noexcept {
  noteMalloc();
  const bool powerOfTwo = alignment != 0 && (alignment & (alignment - 1)) == 0;
  if (!powerOfTwo || alignment % sizeof(void*) != 0)
    return EINVAL;
  void* result = __libc_memalign(alignment, size);
  if (result == nullptr)
    return ENOMEM;
  *memory = result;
  return 0;
}
void free(void* memory) noexcept {
  __libc_free(memory);
}
}
#endif

namespace redlab::allocation {

void beginCounting() {
  operatorNewCalls = 0;
  mallocCalls = 0;
  countingEnabled = true;
}

AllocationCount endCounting() {
  countingEnabled = false;
  return {operatorNewCalls.load(), mallocCalls.load()};
}

namespace {

// Keeps a pointer observable, so the compiler cannot drop an allocation as unused.
void* volatile escapedPointer = nullptr;

TEST(AllocationCounter, SeesOperatorNew) {
  const AllocationCount count = countAllocations([] {
    std::string text(100, 'x');
    escapedPointer = text.data();
  });
  EXPECT_GE(count.operatorNew, 1);
}

// Only where malloc itself is counted: under a sanitizer malloc belongs to the sanitizer's
// runtime, and that build checks memory errors rather than allocation counts.
#ifdef REDLAB_COUNT_MALLOC
TEST(AllocationCounter, SeesEigenAllocations) {
  const AllocationCount count = countAllocations([] {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(100);
    escapedPointer = v.data();
  });
  EXPECT_GE(count.malloc, 1);
}
#endif

}  // namespace
}  // namespace redlab::allocation
