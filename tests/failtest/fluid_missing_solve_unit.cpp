// Compile-fail test: a fluid without solve_unit (the influence-matrix column the coupler
// needs) must be rejected by concepts::fluid_model; with EPHYRA_FAILTEST_OK it has one.
#include <string>

#include "ephyra/concepts/fluid.hpp"

namespace {

struct Stencil {};

struct MinimalFluid {
  using scalar_type = double;
  using parameters_type = int;
  using stencil_type = Stencil;
  template <class Integrator>
  void setup(const Integrator&, double) {}
  void set_frame_velocity(const ephyra::Vector2&) {}
  void set_frame_offset(const ephyra::Vector2&) {}
  [[nodiscard]] ephyra::Vector2 frame_velocity() const { return ephyra::Vector2::Zero(); }
  [[nodiscard]] ephyra::Vector2 frame_offset() const { return ephyra::Vector2::Zero(); }
  ephyra::Vector& begin_step(double) { return m_rhs; }
  void add_point_force(const ephyra::Vector2&, const ephyra::Vector2&, ephyra::Vector&) const {}
  void solve(const ephyra::Vector&, ephyra::Vector&) {}
#ifdef EPHYRA_FAILTEST_OK
  void solve_unit(ephyra::index_type, ephyra::Vector&) {}
#endif
  void complete_step(const ephyra::Vector&) {}
  [[nodiscard]] Stencil velocity_stencil(const ephyra::Vector2&) const { return {}; }
  [[nodiscard]] ephyra::Vector2 interpolate_velocity(const ephyra::Vector2&) const { return ephyra::Vector2::Zero(); }
  [[nodiscard]] ephyra::index_type num_dofs() const { return 0; }
  [[nodiscard]] const ephyra::Vector& velocity() const { return m_rhs; }
  [[nodiscard]] const ephyra::Vector& pressure() const { return m_rhs; }
  [[nodiscard]] double time() const { return 0.0; }
  void write_vtu(const std::string&) const {}
  ephyra::Vector m_rhs;
};

}  // namespace

static_assert(ephyra::concepts::fluid_model<MinimalFluid>, "MinimalFluid must provide solve_unit(dof, column)");

int main() { return 0; }
