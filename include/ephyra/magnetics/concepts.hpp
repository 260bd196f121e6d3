// Contracts of the magnetics building blocks: a remnant magnetization profile along a
// lappet (paper Eq. (8)-(9)) and a uniform field waveform B0(t) (paper Fig. 2(b)).
// Declared in ephyra::concepts (the project's home of concepts) and re-exported in ephyra::magnetics.
#pragma once

#include <concepts>

#include "ephyra/magnetics/magnetization.hpp"
#include "ephyra/types.hpp"

namespace ephyra::concepts {

/// \brief A remnant magnetization along a lappet, in the material frame.
template <class P>
concept magnetization_profile = requires(const P& profile, double s_bar) {
  // the material-frame magnetization (A/m) at normalised arc length s_bar in [0, 1]
  { profile.at(s_bar) } -> std::same_as<magnetics::MaterialMagnetization>;
};

/// \brief A spatially uniform, time-varying magnetic field B0(t) with a fixed direction.
template <class W>
concept field_waveform = requires(const W& waveform, double t) {
  // the lab-frame flux density (T) at time t (s)
  { waveform.field(t) } -> std::convertible_to<Vector2>;
  // its signed component along the field direction (T)
  { waveform.amplitude(t) } -> std::convertible_to<double>;
};

}  // namespace ephyra::concepts

namespace ephyra::magnetics {

using concepts::field_waveform;
using concepts::magnetization_profile;

}  // namespace ephyra::magnetics
