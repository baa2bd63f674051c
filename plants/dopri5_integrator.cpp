#include <boost/numeric/odeint.hpp>

#include "plants/adaptive_period.hpp"
#include "plants/period_integrator.hpp"

namespace ctrlbench {
namespace {
namespace odeint = boost::numeric::odeint;

class Dopri5 final : public PeriodIntegrator {
 public:
  Dopri5(double abs_tol, double rel_tol, double first_step)
      : stepper_(Stepper::error_checker_type(abs_tol, rel_tol)), dt_(first_step) {}

  bool advance(OdeState& z, double t0, double t1, const OdeSystem& s) noexcept override {
    auto f = [&s](const OdeState& x, OdeState& dx, double t) { s.rhs(x, dx, t, s.ctx); };
    return detail::adaptive_period(stepper_, f, z, t0, t1, dt_);
  }

 private:
  using Stepper = odeint::controlled_runge_kutta<odeint::runge_kutta_dopri5<OdeState>>;
  Stepper stepper_;
  double dt_;
};

}  // namespace

std::unique_ptr<PeriodIntegrator> make_dopri5_integrator(double abs_tol, double rel_tol,
                                                         double first_step) {
  return std::make_unique<Dopri5>(abs_tol, rel_tol, first_step);
}

}  // namespace ctrlbench
