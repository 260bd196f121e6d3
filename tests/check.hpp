// ephyra's test harness: a hundred lines instead of a framework.
//   EPHYRA_CHECK(expr)                 the expression holds
//   EPHYRA_CHECK_NEAR(a, b, tol)       |a - b| <= tol (norm of the difference for Eigen types)
//   EPHYRA_CHECK_REL(a, b, tol)        |a - b| <= tol * |b| (norms for Eigen types)
//   EPHYRA_CHECK_THROWS(expr, Type)    evaluating expr throws Type (or a type derived from it)
//   ephyra::test::throws_with<Type>(f, text)  f() throws Type and its message contains text
// and main() ends with `return ephyra::test::report();`. A failure prints
// `file(line): expression` with the values; a static guard aborts the program
// if main forgot to call report(), so a test cannot pass by not reporting.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <type_traits>

namespace ephyra::test {

namespace detail {

struct Counters {
  int checks = 0;
  int failures = 0;
  bool reported = false;
  ~Counters() {
    if (!reported) {
      std::fprintf(stderr, "ephyra::test: main() returned without calling ephyra::test::report()\n");
      std::abort();
    }
  }
};

inline Counters& counters() {
  static Counters c;
  return c;
}

template <class T>
concept has_norm = requires(const T& t) { t.norm(); };

template <class A, class B>
double distance(const A& a, const B& b) {
  if constexpr (has_norm<A>) {
    return (a - b).norm();
  } else {
    return std::abs(static_cast<double>(a) - static_cast<double>(b));
  }
}

template <class A>
double magnitude(const A& a) {
  if constexpr (has_norm<A>) {
    return a.norm();
  } else {
    return std::abs(static_cast<double>(a));
  }
}

template <class A>
std::string show(const A& a) {
  std::ostringstream os;
  os.precision(10);
  if constexpr (has_norm<A>) {
    os << "[" << a.transpose() << "]";
  } else {
    os << a;
  }
  return os.str();
}

inline void record(bool ok, const char* file, int line, const std::string& message) {
  auto& c = counters();
  ++c.checks;
  if (!ok) {
    ++c.failures;
    std::cerr << file << "(" << line << "): check failed: " << message << "\n";
  }
}

}  // namespace detail

/// \brief Prints the summary and returns the process exit code (0 when every check passed).
inline int report() {
  auto& c = detail::counters();
  c.reported = true;
  std::cout << (c.checks - c.failures) << " passed, " << c.failures << " failed\n";
  return (c.failures == 0 && c.checks > 0) ? EXIT_SUCCESS : EXIT_FAILURE;
}

/// \brief True when f() throws an `Exception` whose message contains `text` (a bad parameter
/// must name itself); prints the message when the text is missing.
template <class Exception, class F>
bool throws_with(F&& f, const std::string& text) {
  try {
    f();
  } catch (const Exception& e) {
    const bool ok = std::string(e.what()).find(text) != std::string::npos;
    if (!ok) std::cerr << "message lacks '" << text << "': " << e.what() << "\n";
    return ok;
  } catch (...) {
    return false;
  }
  return false;
}

/// \brief Number of failed checks so far (for tests that stop early on a broken premise).
inline int failures() { return detail::counters().failures; }

}  // namespace ephyra::test

#define EPHYRA_CHECK(expr) \
  ::ephyra::test::detail::record(static_cast<bool>(expr), __FILE__, __LINE__, #expr)

#define EPHYRA_CHECK_NEAR(a, b, tol)                                                              \
  do {                                                                                           \
    const auto& ephyra_a_ = (a);                                                                 \
    const auto& ephyra_b_ = (b);                                                                 \
    const double ephyra_d_ = ::ephyra::test::detail::distance(ephyra_a_, ephyra_b_);             \
    const double ephyra_t_ = static_cast<double>(tol);                                           \
    ::ephyra::test::detail::record(ephyra_d_ <= ephyra_t_, __FILE__, __LINE__,                   \
        std::string(#a " ~ " #b ": ") + ::ephyra::test::detail::show(ephyra_a_) + " vs " +       \
        ::ephyra::test::detail::show(ephyra_b_) + ", |diff| = " + std::to_string(ephyra_d_) +    \
        " > tol " + std::to_string(ephyra_t_));                                                   \
  } while (false)

#define EPHYRA_CHECK_REL(a, b, tol)                                                               \
  do {                                                                                           \
    const auto& ephyra_a_ = (a);                                                                 \
    const auto& ephyra_b_ = (b);                                                                 \
    const double ephyra_d_ = ::ephyra::test::detail::distance(ephyra_a_, ephyra_b_);             \
    const double ephyra_t_ = static_cast<double>(tol) * ::ephyra::test::detail::magnitude(ephyra_b_); \
    ::ephyra::test::detail::record(ephyra_d_ <= ephyra_t_, __FILE__, __LINE__,                   \
        std::string(#a " ~ " #b " (relative): ") + ::ephyra::test::detail::show(ephyra_a_) +     \
        " vs " + ::ephyra::test::detail::show(ephyra_b_) + ", |diff|/|b| = " +                   \
        std::to_string(ephyra_d_ / ::ephyra::test::detail::magnitude(ephyra_b_)) + " > " +       \
        std::to_string(static_cast<double>(tol)));                                               \
  } while (false)

#define EPHYRA_CHECK_THROWS(expr, Type)                                                          \
  do {                                                                                           \
    bool ephyra_thrown_ = false;                                                                 \
    try {                                                                                        \
      (void)(expr);                                                                              \
    } catch (const Type&) {                                                                      \
      ephyra_thrown_ = true;                                                                     \
    } catch (...) {                                                                              \
    }                                                                                            \
    ::ephyra::test::detail::record(ephyra_thrown_, __FILE__, __LINE__,                           \
                                   #expr " should throw " #Type);                                \
  } while (false)
