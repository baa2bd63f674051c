#pragma once
/// @file
/// Boost.Odeint over one control period, for plants whose input is not held (an amplifier of
/// finite bandwidth) or when odeint is asked for. The state has four entries [x, ẋ, h, u_a].
/// Steppers own their scratch space, sized once at construction.

#include <array>
#include <memory>

namespace ctrlbench {

using OdeState = std::array<double, 4>;

/// ż = f(z, t) and its Jacobian, as plain function pointers with a context: no allocation
/// and no std::function on the hot path.
struct OdeSystem {
  void (*rhs)(const OdeState& z, OdeState& dz, double t, const void* ctx) = nullptr;
  /// ∂f/∂z row-major into `jac`, ∂f/∂t into `dfdt`.
  void (*jacobian)(const OdeState& z, std::array<double, 16>& jac, OdeState& dfdt, double t,
                   const void* ctx) = nullptr;
  const void* ctx = nullptr;
};

class PeriodIntegrator {
 public:
  virtual ~PeriodIntegrator() = default;
  /// Integrates `z` from t0 to t1 adaptively. Returns false if it could not reach t1.
  virtual bool advance(OdeState& z, double t0, double t1, const OdeSystem& system) noexcept = 0;
};

/// Controlled Dormand-Prince 5(4), error tolerance abs + rel·|z| per component.
std::unique_ptr<PeriodIntegrator> make_dopri5_integrator(double abs_tol, double rel_tol,
                                                         double first_step);
/// Controlled Rosenbrock 4 (L-stable, for stiff plants), same tolerances.
std::unique_ptr<PeriodIntegrator> make_rosenbrock4_integrator(double abs_tol, double rel_tol,
                                                              double first_step);

}  // namespace ctrlbench
