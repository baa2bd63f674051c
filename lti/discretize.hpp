#pragma once
/// @file
/// Continuous to discrete at period T, as scipy.signal.cont2discrete and Octave's c2d define
/// each method (docs/lti.md):
///  - zoh: [[Ad, Bd], [0, I]] = e^([[A, B], [0, 0]]·T), Cd = C, Dd = D;
///  - foh: the triangle hold, from e^([[A·T, B·T, 0], [0, 0, I], [0, 0, 0]]): Bd = M12 − M13 + M11·M13,
///    Dd = D + C·M13 (SciPy's formulas, Octave's in other symbols);
///  - tustin: s = (2/T)·(z − 1)/(z + 1); with prewarp at ω0 s = (ω0/tan(ω0·T/2))·(z − 1)/(z + 1),
///    exact at ω0;
///  - matched (zeros-poles-gain only): z = e^(s·T) for each pole and zero, zeros at infinity
///    but one at z = −1, the gain matched at s = 0 (or, where a pole or zero lies there, at the
///    first multiple of 0.1/T clear of them), as Octave's c2d.

#include "lti/lti_model.hpp"

namespace ctrlbench::lti {

StateSpace c2d_zoh(const StateSpace& ss, double T);
StateSpace c2d_foh(const StateSpace& ss, double T);
/// `prewarp_rad_s` 0: plain tustin; else ω0 in rad/s (below π/T).
StateSpace c2d_tustin(const StateSpace& ss, double T, double prewarp_rad_s = 0.0);
Zpk c2d_matched(const Zpk& zpk, double T);

}  // namespace ctrlbench::lti
