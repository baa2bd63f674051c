#include "lti/conversions.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Eigenvalues>

#include "lti/frequency_response.hpp"

namespace ctrlbench::lti {
namespace {

using Complex = std::complex<double>;

Polynomial without_leading_zeros(const Polynomial& p) {
  auto first = std::find_if(p.begin(), p.end(), [](double c) { return c != 0.0; });
  if (first == p.end()) return {0.0};
  return Polynomial(first, p.end());
}

// One section's state space: (num)/(den), den of degree 0 to 2. A quadratic's companion form
// is scaled by √|a0| in its second state so that both states carry the same magnitude (a
// kHz resonance has a0 ≈ 1e7..1e9, which the matrix exponential would meet unbalanced).
StateSpace section_state_space(const TransferFunction& tf) {
  const Polynomial den = tf.den;
  Polynomial num(den.size(), 0.0);
  std::copy(tf.num.begin(), tf.num.end(), num.end() - static_cast<std::ptrdiff_t>(tf.num.size()));
  const double lead = den[0];
  StateSpace s;
  const int n = static_cast<int>(den.size()) - 1;
  s.d = Eigen::MatrixXd::Constant(1, 1, num[0] / lead);
  s.a = Eigen::MatrixXd::Zero(n, n);
  s.b = Eigen::MatrixXd::Zero(n, 1);
  s.c = Eigen::MatrixXd::Zero(1, n);
  if (n == 0) return s;
  // Remainder after the feed-through: num/lead − d·den/lead, of degree n − 1.
  std::vector<double> r(n), a(n);
  for (int i = 0; i < n; ++i) {
    a[i] = den[i + 1] / lead;
    r[i] = num[i + 1] / lead - s.d(0, 0) * a[i];
  }
  const double scale = n == 2 && a[1] != 0.0 ? std::sqrt(std::abs(a[1])) : 1.0;
  s.b(0, 0) = 1.0;
  s.a(0, 0) = -a[0];
  s.c(0, 0) = r[0];
  if (n == 2) {
    s.a(0, 1) = -a[1] / scale;
    s.a(1, 0) = scale;
    s.c(0, 1) = r[1] / scale;
  }
  // Input and output share the gain: B·t and C/t give the same response.
  const double c_norm = s.c.norm();
  if (c_norm > 0.0) {
    const double t = std::sqrt(c_norm);
    s.b *= t;
    s.c /= t;
  }
  return s;
}

// second after first: u → first → second → y.
StateSpace series(const StateSpace& first, const StateSpace& second) {
  const auto n1 = first.a.rows(), n2 = second.a.rows();
  StateSpace s;
  s.a = Eigen::MatrixXd::Zero(n1 + n2, n1 + n2);
  s.a.topLeftCorner(n1, n1) = first.a;
  s.a.bottomRightCorner(n2, n2) = second.a;
  s.a.bottomLeftCorner(n2, n1) = second.b * first.c;
  s.b.resize(n1 + n2, 1);
  s.b << first.b, second.b * first.d;
  s.c.resize(1, n1 + n2);
  s.c << second.d * first.c, second.c;
  s.d = second.d * first.d;
  return s;
}

// The real factors of a list with conjugate pairs: quadratics of the pairs (those of positive
// imaginary part stand for both), then the real values two by two, then one linear left over.
std::vector<Polynomial> real_factors(const std::vector<Complex>& values) {
  std::vector<Polynomial> quadratics;
  std::vector<double> reals;
  for (const Complex& v : values) {
    if (v.imag() > 0.0) quadratics.push_back({1.0, -2.0 * v.real(), std::norm(v)});
    if (v.imag() == 0.0) reals.push_back(v.real());
  }
  std::sort(reals.begin(), reals.end());
  std::size_t i = 0;
  for (; i + 1 < reals.size(); i += 2) quadratics.push_back({1.0, -(reals[i] + reals[i + 1]), reals[i] * reals[i + 1]});
  if (i < reals.size()) quadratics.push_back({1.0, -reals[i]});
  return quadratics;
}

}  // namespace

std::vector<Complex> roots(const Polynomial& p) {
  Polynomial q = without_leading_zeros(p);
  std::vector<Complex> out;
  while (q.size() > 1 && q.back() == 0.0) {  // exact roots at 0, as numpy.roots
    q.pop_back();
    out.emplace_back(0.0, 0.0);
  }
  const auto n = static_cast<Eigen::Index>(q.size()) - 1;
  if (n < 1) return out;
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index j = 0; j < n; ++j) companion(0, j) = -q[j + 1] / q[0];
  for (Eigen::Index i = 1; i < n; ++i) companion(i, i - 1) = 1.0;
  const Eigen::VectorXcd eig = Eigen::EigenSolver<Eigen::MatrixXd>(companion, false).eigenvalues();
  for (Eigen::Index i = 0; i < n; ++i) out.push_back(eig(i));
  return out;
}

TransferFunction section_tf(const Section& s) {
  Polynomial num = without_leading_zeros({s[0], s[1], s[2]});
  Polynomial den = without_leading_zeros({s[3], s[4], s[5]});
  while (num.size() > 1 && den.size() > 1 && num.back() == 0.0 && den.back() == 0.0) {
    num.pop_back();
    den.pop_back();
  }
  return {num, den};
}

Zpk to_zpk(const TransferFunction& tf) {
  const Polynomial num = without_leading_zeros(tf.num);
  Zpk z;
  z.gain = num[0] / tf.den[0];
  if (z.gain != 0.0) z.zeros = roots(num);
  z.poles = roots(tf.den);
  return z;
}

Zpk to_zpk(const Sections& sos) {
  Zpk out;
  for (const Section& s : sos) {
    const Zpk part = to_zpk(section_tf(s));
    out.gain *= part.gain;
    out.zeros.insert(out.zeros.end(), part.zeros.begin(), part.zeros.end());
    out.poles.insert(out.poles.end(), part.poles.begin(), part.poles.end());
  }
  if (out.gain == 0.0) out.zeros.clear();
  return out;
}

std::vector<Complex> transmission_zeros(const StateSpace& ss, int input) {
  const auto n = ss.a.rows();
  const Eigen::MatrixXd b = ss.b.col(input);
  const double d = ss.d(0, input);
  std::vector<Complex> out;
  if (d != 0.0) {
    const Eigen::VectorXcd z = Eigen::EigenSolver<Eigen::MatrixXd>(ss.a - b * ss.c / d, false).eigenvalues();
    out.assign(z.data(), z.data() + z.size());
    return out;
  }
  // The pencil scaled to unit norm, so that "infinite" (β ≈ 0) is judged on one scale.
  Eigen::MatrixXd m(n + 1, n + 1);
  m << ss.a, b, ss.c, Eigen::MatrixXd::Zero(1, 1);
  const double scale = std::max(m.norm(), 1e-300);
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(n + 1, n + 1);
  e.topLeftCorner(n, n).setIdentity();
  Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> ges(m / scale, e, false);
  const Eigen::VectorXcd alphas = ges.alphas();
  const Eigen::VectorXd betas = ges.betas();
  for (Eigen::Index i = 0; i < alphas.size(); ++i) {
    if (std::abs(betas(i)) > 1e-9 * std::abs(alphas(i))) out.push_back(scale * alphas(i) / betas(i));
  }
  return out;
}

Zpk to_zpk(const StateSpace& ss, int input) {
  Zpk z;
  const Eigen::VectorXcd p = Eigen::EigenSolver<Eigen::MatrixXd>(ss.a, false).eigenvalues();
  z.poles.assign(p.data(), p.data() + p.size());
  z.zeros = transmission_zeros(ss, input);
  // The gain that makes k·Π(s − z)/Π(s − p) the response at a point away from both.
  double radius = 1.0;
  for (const Complex& v : z.poles) radius = std::max(radius, std::abs(v));
  for (const Complex& v : z.zeros) radius = std::max(radius, std::abs(v));
  const Complex at(0.3 * radius, 1.7 * radius);
  const Complex h = evaluate(ss, at, input);
  z.gain = (h / evaluate(Zpk{z.zeros, z.poles, 1.0}, at)).real();
  if (z.gain == 0.0) z.zeros.clear();
  return z;
}

Zpk to_zpk(const Form& form, int input) {
  return std::visit([input](const auto& f) -> Zpk {
    using T = std::decay_t<decltype(f)>;
    if constexpr (std::is_same_v<T, Zpk>) {
      return f;
    } else if constexpr (std::is_same_v<T, StateSpace>) {
      return to_zpk(f, input);
    } else {
      return to_zpk(f);
    }
  }, form);
}

namespace {

std::vector<StateSpace> zpk_sections(const Zpk& zpk) {
  std::vector<Polynomial> dens = real_factors(zpk.poles);
  std::vector<Polynomial> nums = real_factors(zpk.zeros);
  if (dens.empty()) dens.push_back({1.0});
  // Quadratic zeros come first and meet quadratic poles (there are no more of them than of
  // pole quadratics); a linear zero goes to the next section, which has room for it.
  nums.resize(dens.size(), Polynomial{1.0});
  for (double& c : nums[0]) c *= zpk.gain;
  std::vector<StateSpace> out;
  for (std::size_t i = 0; i < dens.size(); ++i) out.push_back(section_state_space({nums[i], dens[i]}));
  return out;
}

std::vector<StateSpace> sos_sections(const Sections& sos) {
  std::vector<StateSpace> out;
  for (const Section& s : sos) out.push_back(section_state_space(section_tf(s)));
  return out;
}

}  // namespace

StateSpace in_series(const std::vector<StateSpace>& parts) {
  StateSpace s = parts.at(0);
  for (std::size_t i = 1; i < parts.size(); ++i) s = series(s, parts[i]);
  return s;
}

std::vector<StateSpace> sections_of(const Form& form) {
  if (const auto* sos = std::get_if<Sections>(&form)) return sos_sections(*sos);
  if (std::holds_alternative<StateSpace>(form)) return {std::get<StateSpace>(form)};
  return zpk_sections(to_zpk(form));
}

StateSpace to_state_space(const Zpk& zpk) { return in_series(zpk_sections(zpk)); }

StateSpace to_state_space(const Sections& sos) { return in_series(sos_sections(sos)); }

StateSpace to_state_space(const Form& form) {
  return std::visit([](const auto& f) -> StateSpace {
    using T = std::decay_t<decltype(f)>;
    if constexpr (std::is_same_v<T, StateSpace>) {
      return f;
    } else if constexpr (std::is_same_v<T, TransferFunction>) {
      return to_state_space(to_zpk(f));
    } else {
      return to_state_space(f);
    }
  }, form);
}

int order_of(const Form& form) {
  return to_state_space(form).order();
}

}  // namespace ctrlbench::lti
