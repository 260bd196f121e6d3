// Compile-fail test of the Swimmer composite: a field waveform without amplitude(t) does not
// model concepts::field_waveform, and Swimmer's static_assert says so in a sentence.
// With -DEPHYRA_FAILTEST_OK the member exists and the file compiles (the failure is the concept's).
#include "ephyra/beam.hpp"
#include "ephyra/coupling.hpp"
#include "ephyra/fluid.hpp"
#include "ephyra/magnetics.hpp"
#include "ephyra/swimmer.hpp"
#include "ephyra/time.hpp"

namespace {

/// A constant vertical field, complete except, unless EPHYRA_FAILTEST_OK, for amplitude(t).
struct SteadyField {
  [[nodiscard]] ephyra::Vector2 field(double) const { return {0.0, 1e-3}; }
#ifdef EPHYRA_FAILTEST_OK
  [[nodiscard]] double amplitude(double) const { return 1e-3; }
#endif
};

using BadSwimmer = ephyra::Swimmer<ephyra::beam::CorotationalBeam, ephyra::fluid::StokesFluid,
                                   ephyra::coupling::LagrangeMultiplierCoupling, ephyra::time::Newmark, SteadyField>;

}  // namespace

// instantiates the class template (and with it the static_asserts at the top of its body)
static_assert(sizeof(BadSwimmer) > 0);

int main() { return 0; }
