// No allocation in the swimmer's time loop once warm (the common brief's rule): Swimmer::step
// and the HistoryRecorder observer, counted by a global operator new (std containers,
// std::function) and Eigen's malloc guard (EIGEN_RUNTIME_NO_MALLOC through eigen_assert), on
// the steps that add no influence column (a column is computed, and stored, the first time a
// fluid dof comes within reach of the beam: coupling/influence_cache.hpp).
// ctest-labels: unit;swimmer
#include <atomic>

namespace {
std::atomic<long> g_eigen_violations{0};
}
#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x)                              \
  do {                                               \
    if (!static_cast<bool>(x)) ++g_eigen_violations; \
  } while (false)

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <new>

#include <Eigen/Core>

#include "check.hpp"
#include "ephyra/presets.hpp"
#include "ephyra/swimmer.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
// the nothrow forms too (std::stable_sort's temporary buffer): every form must pair with the
// std::free below, or AddressSanitizer reports an alloc-dealloc mismatch
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

int main() {
  using namespace ephyra;
  std::cout << std::unitbuf;
  presets::JellyfishbotParameters p;
  p.beam_elements = 40;
  p.fluid_fine_size = 0.1e-3;
  p.fluid_coarse_size = 0.4e-3;
  p.fluid_growth = 1.3;
  p.actuation_frequency = 20.0;
  p.time_step = 2.5e-4;
  auto s = presets::jellyfishbot(p);
  const auto path = std::filesystem::temp_directory_path() / "ephyra_test_swimmer_allocation.csv";
  HistoryRecorder history(path, 1000);
  s.integrate(20, history);  // warm: workspaces sized, most influence columns cached
  long allocations = 0;
  int clean_steps = 0, steps_with_new_columns = 0;
  for (int n = 0; n < 40; ++n) {
    const long a = g_allocations.load(), e = g_eigen_violations.load();
    Eigen::internal::set_is_malloc_allowed(false);
    s.integrate(1, history);
    Eigen::internal::set_is_malloc_allowed(true);
    const long used = (g_allocations.load() - a) + (g_eigen_violations.load() - e);
    if (s.coupler().diagnostics().new_columns == 0) {
      allocations += used;
      ++clean_steps;
    } else {
      ++steps_with_new_columns;
    }
  }
  std::cout << "swimmer steps without new influence columns: " << clean_steps << " (allocations " << allocations
            << "); steps that added columns: " << steps_with_new_columns << "; columns cached "
            << s.coupler().cached_columns() << "\n";
  EPHYRA_CHECK(clean_steps >= 10);
  EPHYRA_CHECK(allocations == 0);
  std::filesystem::remove(path);
  return ephyra::test::report();
}
