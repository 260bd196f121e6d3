// The program every consumer test builds (add_subdirectory, find_package, FetchContent):
// it includes only the umbrella header and checks closed forms of the velocity-form
// integrators (Newmark 1959; Chung & Hulbert, J. Appl. Mech. 60, 371, 1993), so a package
// that compiles but ships wrong or mixed-up headers still fails. Exit code 0 = all held.
#include <ephyra/ephyra.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

// The C++20 requirement must reach the consumer through ephyra::ephyra's compile
// features: none of the consumer projects sets CMAKE_CXX_STANDARD.
static_assert(__cplusplus >= 202002L, "ephyra::ephyra did not propagate cxx_std_20");
static_assert(ephyra::concepts::integrator_model<ephyra::time::Newmark>);
static_assert(ephyra::concepts::integrator_model<ephyra::time::GeneralizedAlpha>);

namespace {

int g_failures = 0;

void expect_near(const char* what, double got, double want, double rel_tol) {
  const double scale = std::max(1.0, std::abs(want));
  if (!(std::abs(got - want) <= rel_tol * scale)) {
    std::printf("FAIL %s: got %.17g, want %.17g\n", what, got, want);
    ++g_failures;
  }
}

// Ten steps of a unit mass under a constant force g (no internal force), started at
// rest-consistent a_0 = g. Every member of the Newmark / generalized-alpha family
// integrates constant acceleration exactly: d(t) = d0 + v0 t + g t^2 / 2, v(t) = v0 + g t.
template <class Integrator>
void check_constant_acceleration(const char* name, const Integrator& integrator) {
  const double dt = 2.5e-3;
  const int steps = 10;
  const ephyra::Vector2 g(0.0, -9.81);
  const ephyra::Vector2 d0(0.1, 0.2);
  const ephyra::Vector2 v0(0.3, -0.4);

  ephyra::time::SecondOrderState s;
  s.resize(2);
  s.d = d0;
  s.v = v0;
  s.a = g;
  ephyra::Vector d_hat(2), a_hat(2), v_new(2);
  const auto w = integrator.weights(dt);
  for (int n = 0; n < steps; ++n) {
    integrator.predict_second_order(w, s.d, s.v, s.a, d_hat, a_hat);
    // w_m a_{n+1} + (1 - w_m) a_n = g with a_{n+1} = a_hat + c_a v_{n+1}.
    v_new = (g - (1.0 - w.w_m) * s.a - w.w_m * a_hat) / (w.w_m * w.c_a);
    ephyra::time::complete_second_order(w, d_hat, a_hat, v_new, s);
  }
  const double t = steps * dt;
  const ephyra::Vector2 d_exact = d0 + v0 * t + 0.5 * t * t * g;
  const ephyra::Vector2 v_exact = v0 + t * g;
  for (int i = 0; i < 2; ++i) {
    expect_near((std::string(name) + " d").c_str(), s.d(i), d_exact(i), 1e-12);
    expect_near((std::string(name) + " v").c_str(), s.v(i), v_exact(i), 1e-12);
    expect_near((std::string(name) + " a").c_str(), s.a(i), g(i), 1e-10);
  }
}

}  // namespace

int main() {
  using ephyra::time::GeneralizedAlpha;
  using ephyra::time::Newmark;

  // Velocity-form weights of Newmark's method: c_a = 1/(gamma dt), c_d = beta dt / gamma.
  const double dt = 1e-3;
  const Newmark paper;  // the paper's gamma = 1, beta = 0.5
  const auto w = paper.weights(dt);
  expect_near("newmark c_a", w.c_a, 1.0 / (1.0 * dt), 1e-14);
  expect_near("newmark c_d", w.c_d, 0.5 * dt / 1.0, 1e-14);
  expect_near("newmark w_m", w.w_m, 1.0, 0.0);
  expect_near("newmark w_f", w.w_f, 1.0, 0.0);

  // Chung & Hulbert (1993), eqs. 25-27 with rho_inf = 0.5:
  // alpha_m = 0, alpha_f = 1/3, gamma = 5/6, beta = (4/3)^2 / 4 = 4/9.
  const GeneralizedAlpha alpha(ephyra::time::GeneralizedAlphaParameters{0.5});
  expect_near("alpha gamma", alpha.gamma(), 5.0 / 6.0, 1e-15);
  expect_near("alpha beta", alpha.beta(), 4.0 / 9.0, 1e-15);
  expect_near("alpha w_f", alpha.weights(dt).w_f, 2.0 / 3.0, 1e-15);

  check_constant_acceleration("newmark(1, 1/2)", paper);
  check_constant_acceleration("newmark(1/2, 1/4)", Newmark(ephyra::time::NewmarkParameters{0.5, 0.25}));
  check_constant_acceleration("generalized-alpha(0.5)", alpha);

  // Bad input is an ephyra::InvalidParameter that names the parameter.
  bool threw = false;
  try {
    const Newmark bad(ephyra::time::NewmarkParameters{1.5, 0.25});
  } catch (const ephyra::InvalidParameter& e) {
    threw = std::string(e.what()).find("newmark.gamma") != std::string::npos;
  }
  if (!threw) {
    std::printf("FAIL gamma = 1.5 did not throw an InvalidParameter naming newmark.gamma\n");
    ++g_failures;
  }

  std::printf("ephyra consumer: %s\n", g_failures == 0 ? "all checks passed" : "FAILED");
  return g_failures == 0 ? 0 : 1;
}
