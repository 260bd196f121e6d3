// Counts heap allocations for the "no allocation in the time loop" tests: a replacement of
// every global operator new/delete form (std containers, std::function, std::stable_sort's
// nothrow buffer, over-aligned types) and Eigen's own guard (EIGEN_RUNTIME_NO_MALLOC, whose
// eigen_assert is turned into a counter so Release builds check it too). Include it FIRST,
// before any Eigen header, in exactly one translation unit of a test executable.
#pragma once

#include <atomic>

namespace ephyra::test {
inline std::atomic<long> eigen_violations{0};
inline std::atomic<long> heap_allocations{0};
}  // namespace ephyra::test

#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x)                                                   \
  do {                                                                    \
    if (!static_cast<bool>(x)) ++::ephyra::test::eigen_violations;        \
  } while (false)

#include <cstdlib>
#include <new>

#include <Eigen/Core>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

// Every form allocates with malloc/aligned_alloc and frees with free, so each new/delete
// pair meets the same heap (AddressSanitizer checks that they match).
void* operator new(std::size_t n) {
  ++ephyra::test::heap_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++ephyra::test::heap_allocations;
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void* operator new(std::size_t n, std::align_val_t a) {
  ++ephyra::test::heap_allocations;
  const auto al = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace ephyra::test {

/// \brief Heap allocations of both kinds (operator new and Eigen's guard) made while f() runs.
template <class F>
long count_allocations(F&& f) {
  const long a = heap_allocations.load(), e = eigen_violations.load();
  Eigen::internal::set_is_malloc_allowed(false);
  f();
  Eigen::internal::set_is_malloc_allowed(true);
  return (heap_allocations.load() - a) + (eigen_violations.load() - e);
}

}  // namespace ephyra::test
