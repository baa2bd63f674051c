#include "lti/lti_form.hpp"

#include <array>
#include <cmath>

#include "core/config_error.hpp"
#include "lti/matrix_reading.hpp"

namespace ctrlbench::lti {
namespace {

struct FormKeys {
  const char* name;
  std::vector<const char*> keys;
};

const std::array<FormKeys, 4>& form_keys() {
  static const std::array<FormKeys, 4> forms{{{"num/den", {"num", "den"}},
                                              {"zeros/poles/gain", {"zeros", "poles", "gain"}},
                                              {"A/B/C/D", {"A", "B", "C", "D"}},
                                              {"sos", {"sos"}}}};
  return forms;
}

bool any_of_keys(const nlohmann::json& fields, const FormKeys& f) {
  for (const char* k : f.keys) {
    if (fields.contains(k)) return true;
  }
  return false;
}

// Drops leading zeros (a polynomial's degree is that of its first non-zero coefficient).
Polynomial trimmed(Polynomial p) {
  std::size_t first = 0;
  while (first + 1 < p.size() && p[first] == 0.0) ++first;
  return Polynomial(p.begin() + static_cast<std::ptrdiff_t>(first), p.end());
}

void check_order(int order, const std::string& field) {
  if (order > kMaxOrder) {
    throw ConfigError(field + ": order " + std::to_string(order) + " is above the cap of " + std::to_string(kMaxOrder));
  }
}

TransferFunction read_tf(const nlohmann::json& f, const std::string& who) {
  const Polynomial den = read_vector(f.at("den"), who + ".den");
  if (den.empty()) throw ConfigError(who + ".den: empty; a denominator has one coefficient at least");
  if (den[0] == 0.0) {
    throw ConfigError(who + ".den[0] = 0: the leading coefficient of the denominator must not be zero");
  }
  Polynomial num = read_vector(f.at("num"), who + ".num");
  if (num.empty()) throw ConfigError(who + ".num: empty; a numerator has one coefficient at least (0 for none)");
  num = trimmed(num);
  if (num.size() > den.size()) {
    throw ConfigError(who + ".num: degree " + std::to_string(num.size() - 1) + " is above the denominator's " +
                      std::to_string(den.size() - 1) + ": the transfer function is improper");
  }
  check_order(static_cast<int>(den.size()) - 1, who + ".den");
  return {num, den};
}

Zpk read_zpk(const nlohmann::json& f, const std::string& who) {
  if (!f.contains("poles")) throw ConfigError(who + ".poles: missing; the zeros/poles/gain form needs poles and gain");
  if (!f.contains("gain")) throw ConfigError(who + ".gain: missing; the zeros/poles/gain form needs poles and gain");
  Zpk z;
  z.zeros = f.contains("zeros") ? read_complex_list(f.at("zeros"), who + ".zeros") : decltype(z.zeros){};
  z.poles = read_complex_list(f.at("poles"), who + ".poles");
  z.gain = read_finite(f.at("gain"), who + ".gain");
  if (z.zeros.size() > z.poles.size()) {
    throw ConfigError(who + ".zeros: " + std::to_string(z.zeros.size()) + " zeros, more than the " +
                      std::to_string(z.poles.size()) + " poles: the system is improper");
  }
  check_order(static_cast<int>(z.poles.size()), who + ".poles");
  return z;
}

std::string size_text(const Eigen::MatrixXd& m) { return std::to_string(m.rows()) + "x" + std::to_string(m.cols()); }

StateSpace read_ss(const nlohmann::json& f, const std::string& who, int inputs) {
  for (const char* k : {"A", "B", "C", "D"}) {
    if (!f.contains(k)) throw ConfigError(who + "." + k + ": missing; the A/B/C/D form needs A, B, C and D");
  }
  StateSpace s;
  s.a = read_matrix(f.at("A"), who + ".A");
  const auto n = s.a.rows();
  if (n == 0) throw ConfigError(who + ".A: empty; a static gain is num [k], den [1]");
  if (s.a.cols() != n) throw ConfigError(who + ".A: " + size_text(s.a) + ", not square");
  check_order(static_cast<int>(n), who + ".A");
  s.b = read_matrix(f.at("B"), who + ".B");
  s.c = read_matrix(f.at("C"), who + ".C");
  s.d = read_matrix(f.at("D"), who + ".D");
  const std::string want_inputs = std::to_string(inputs) + (inputs == 1 ? " input" : " inputs");
  if (s.b.rows() != n || s.b.cols() != inputs) {
    throw ConfigError(who + ".B: " + size_text(s.b) + ", expected " + std::to_string(n) + "x" + std::to_string(inputs) +
                      " (A's " + std::to_string(n) + " states, " + want_inputs + ")");
  }
  if (s.c.rows() != 1 || s.c.cols() != n) {
    throw ConfigError(who + ".C: " + size_text(s.c) + ", expected 1x" + std::to_string(n) + " (one output, A's " +
                      std::to_string(n) + " states)");
  }
  if (s.d.rows() != 1 || s.d.cols() != inputs) {
    throw ConfigError(who + ".D: " + size_text(s.d) + ", expected 1x" + std::to_string(inputs) + " (one output, " +
                      want_inputs + ")");
  }
  return s;
}

Sections read_sos(const nlohmann::json& f, const std::string& who) {
  const Eigen::MatrixXd m = read_matrix(f.at("sos"), who + ".sos", 6);
  if (m.rows() == 0) throw ConfigError(who + ".sos: empty; give one section [b0, b1, b2, a0, a1, a2] at least");
  check_order(2 * static_cast<int>(m.rows()), who + ".sos");
  Sections out;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    const std::string field = who + ".sos[" + std::to_string(i) + "]";
    const Polynomial num = trimmed({m(i, 0), m(i, 1), m(i, 2)});
    const Polynomial den = trimmed({m(i, 3), m(i, 4), m(i, 5)});
    if (den.size() == 1 && den[0] == 0.0) throw ConfigError(field + ": a0, a1 and a2 are all 0: no denominator");
    if (num.size() > den.size()) {
      throw ConfigError(field + ": numerator degree " + std::to_string(num.size() - 1) + " is above the denominator's " +
                        std::to_string(den.size() - 1) + ": the section is improper");
    }
    out.push_back({m(i, 0), m(i, 1), m(i, 2), m(i, 3), m(i, 4), m(i, 5)});
  }
  return out;
}

}  // namespace

bool has_form(const nlohmann::json& fields) {
  for (const auto& f : form_keys()) {
    if (any_of_keys(fields, f)) return true;
  }
  return false;
}

Form read_form(const nlohmann::json& fields, std::string_view owner, int inputs) {
  const std::string who(owner);
  std::vector<std::string> given;
  for (const auto& f : form_keys()) {
    if (any_of_keys(fields, f)) given.emplace_back(f.name);
  }
  if (given.size() != 1) {
    std::string list;
    for (const auto& g : given) list += (list.empty() ? "" : " and ") + g;
    throw ConfigError(who + ": " + (given.empty() ? std::string("no form given") : list + " given") +
                      "; give exactly one of num/den, zeros/poles/gain, A/B/C/D or sos");
  }
  if (inputs != 1 && given[0] != "A/B/C/D") {
    throw ConfigError(who + ": " + std::to_string(inputs) + " inputs need the A/B/C/D form, got " + given[0]);
  }
  if (given[0] == "num/den") {
    if (!fields.contains("num") || !fields.contains("den")) {
      throw ConfigError(who + "." + (fields.contains("num") ? "den" : "num") + ": missing; the num/den form needs both");
    }
    return read_tf(fields, who);
  }
  if (given[0] == "zeros/poles/gain") return read_zpk(fields, who);
  if (given[0] == "A/B/C/D") return read_ss(fields, who, inputs);
  return read_sos(fields, who);
}

}  // namespace ctrlbench::lti
