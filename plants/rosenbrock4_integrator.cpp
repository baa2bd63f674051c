// Compiled as C++17 (see plants/CMakeLists.txt): Boost 1.74's uBLAS, which odeint's
// rosenbrock4 is built on, calls std::allocator::construct, removed in C++20.
#include <boost/numeric/odeint.hpp>

#include "plants/adaptive_period.hpp"
#include "plants/period_integrator.hpp"

namespace ctrlbench {
namespace {
namespace odeint = boost::numeric::odeint;
namespace ublas = boost::numeric::ublas;

class Rosenbrock4 final : public PeriodIntegrator {
 public:
  Rosenbrock4(double abs_tol, double rel_tol, double first_step)
      : stepper_(abs_tol, rel_tol), z_(4, 0.0), dt_(first_step) {}

  bool advance(OdeState& z, double t0, double t1, const OdeSystem& s) noexcept override {
    auto f = [&s, this](const ublas::vector<double>& x, ublas::vector<double>& dx, double t) {
      std::copy(x.begin(), x.end(), a_.begin());
      s.rhs(a_, b_, t, s.ctx);
      std::copy(b_.begin(), b_.end(), dx.begin());
    };
    auto jac = [&s, this](const ublas::vector<double>& x, ublas::matrix<double>& j, double t,
                          ublas::vector<double>& dfdt) {
      std::copy(x.begin(), x.end(), a_.begin());
      s.jacobian(a_, jac_, b_, t, s.ctx);
      for (std::size_t r = 0; r < 4; ++r) {
        for (std::size_t c = 0; c < 4; ++c) j(r, c) = jac_[4 * r + c];
        dfdt[r] = b_[r];
      }
    };
    std::copy(z.begin(), z.end(), z_.begin());
    const bool ok = detail::adaptive_period(stepper_, std::make_pair(f, jac), z_, t0, t1, dt_);
    std::copy(z_.begin(), z_.end(), z.begin());
    return ok;
  }

 private:
  odeint::rosenbrock4_controller<odeint::rosenbrock4<double>> stepper_;
  ublas::vector<double> z_;
  OdeState a_{}, b_{};
  std::array<double, 16> jac_{};
  double dt_;
};

}  // namespace

std::unique_ptr<PeriodIntegrator> make_rosenbrock4_integrator(double abs_tol, double rel_tol,
                                                              double first_step) {
  return std::make_unique<Rosenbrock4>(abs_tol, rel_tol, first_step);
}

}  // namespace ctrlbench
