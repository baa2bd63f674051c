#include "reports/reproduction.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace ctrlbench::report {
namespace {

// The paper's published numbers (Li & Yang 2014).
struct Table3Row {
  const char* reference;
  const char* label;
  double settling_ms, overshoot_pct;
};
constexpr Table3Row kTable3[] = {{"step_1um", "1 µm", 1.40, 0.50},
                                 {"step_2um", "2 µm", 1.27, 0.55},
                                 {"step_3um", "3 µm", 1.16, 0.67},
                                 {"step_4um", "4 µm", 0.87, 0.72}};
struct Table4Row {
  const char* reference;
  const char* label;
  double rmse_column_um, max_error_um;  // as printed; the first is dimensionally an MSE (see below)
};
constexpr Table4Row kTable4[] = {{"sine_5hz", "5 Hz", 1.3791e-8, 2.1021e-4},
                                 {"sine_10hz", "10 Hz", 1.0575e-7, 5.0846e-4},
                                 {"sine_20hz", "20 Hz", 1.4110e-6, 0.0019},
                                 {"sine_50hz", "50 Hz", 6.8825e-5, 0.0130},
                                 {"sine_100hz", "100 Hz", 0.0012, 0.0515}};

const Run* find(const Report& r, const std::string& controller_label, const std::string& plant,
                const std::string& reference) {
  const std::string id = controller_label + "/" + plant + "/" + reference;
  for (const Run& run : r.runs) {
    if (run.id == id || run.id.rfind(id + "/", 0) == 0) return &run;
  }
  return nullptr;
}

double metric(const Run* run, const char* key) {
  if (!run) return std::nan("");
  const auto it = run->metrics.find(key);
  return it == run->metrics.end() ? std::nan("") : it->second;
}

// `v·scale` in format `f`, or `missing` for a value that is absent or NaN.
std::string num(double v, const char* f, double scale = 1.0, const char* missing = "–") {
  if (!std::isfinite(v)) return missing;
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v * scale);
  return buf;
}

// A settling time: NaN means the run never stayed in the band.
std::string settling(double v) { return num(v, "%.3f ms", 1e3, "does not settle"); }

// The title, the commands that regenerate the document, and what the run was.
void write_header(std::ostream& os, const Report& r, const Run& probe) {
  const auto& c = r.context;
  os << "# Reproducing Li & Yang 2014 with ctrlbench\n\n"
     << "Generated from a report of the built-in `reproduction` suite (`suites/reproduction.json`):\n\n"
     << "```sh\nbuild/bench/ctrlbench run reproduction -o reports/reproduction.json\n"
     << "build/bench/ctrlbench reproduce reports/reproduction.json -o docs/reproduction.md\n```\n\n"
     << "Run on " << c.value("date", "?") << ", " << c.value("cpu", "?") << ", ctrlbench "
     << c.value("ctrlbench_version", "?") << " (" << c.value("git_sha", "?") << "). TSM+SMDO with Table 2's gains, "
     << "control period " << num(probe.dt_s, "%g") << " s, plant integrator `" << probe.integrator
     << "` (exact discretisation), ideal sensor and amplifier as in the paper.\n\n"
     << "Columns: **li2014** reads Table 1 as coefficients (2ξωn = 1.2315e4 1/s, ωn² = 1.2225e6 1/s², "
     << "ctrlbench's default); **literal** reads it as printed (ξ = 1.2315e4, ωn = 1.2225e6 rad/s); "
     << "**as printed** runs eq. (9) and (12) as printed, on li2014.\n\n";
}

// Table 3 beside each model's settling time and overshoot, and where the other readings end.
void write_table3(std::ostream& os, const Report& r) {
  os << "## Table 3: step responses\n\n"
     << "| step | 1 % settling, paper | li2014 | literal | as printed | overshoot, paper | li2014 | literal | as printed |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& row : kTable3) {
    const Run* a = find(r, "tsm_smdo", "li2014", row.reference);
    const Run* b = find(r, "tsm_smdo", "li2014_literal", row.reference);
    const Run* p = find(r, "tsm_smdo_as_printed", "li2014", row.reference);
    os << "| " << row.label << " | " << num(row.settling_ms, "%.2f ms") << " | "
       << settling(metric(a, "settling_time_s")) << " | " << settling(metric(b, "settling_time_s"))
       << " | " << settling(metric(p, "settling_time_s")) << " | " << num(row.overshoot_pct, "%.2f %%")
       << " | " << num(metric(a, "overshoot_pct"), "%.3f %%") << " | " << num(metric(b, "overshoot_pct"), "%.3f %%")
       << " | " << num(metric(p, "overshoot_pct"), "%.3f %%") << " |\n";
  }
  const Run* lit1 = find(r, "tsm_smdo", "li2014_literal", "step_1um");
  const Run* pr1 = find(r, "tsm_smdo_as_printed", "li2014", "step_1um");
  os << "\nOver the 5 ms runs the literal reading ends at "
     << num(1e-6 + metric(lit1, "steady_state_error_m"), "%.2f µm", 1e6)
     << " of the 1 µm step (mean of the last 10 %), the as-printed equations at "
     << num(1e-6 + metric(pr1, "steady_state_error_m"), "%.2f µm", 1e6) << ".\n\n";
}

// Table 4 beside each model's tracking errors.
void write_table4(std::ostream& os, const Report& r) {
  os << "## Table 4: sine tracking, 4 µm peak-to-peak\n\n"
     << "| sine | paper \"RMSE (µm)\" | paper max error (µm) | li2014 RMSE (µm) | li2014 MSE (µm²) | li2014 max error (µm) "
     << "| literal RMSE (µm) | literal max error (µm) |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& row : kTable4) {
    const Run* a = find(r, "tsm_smdo", "li2014", row.reference);
    const Run* b = find(r, "tsm_smdo", "li2014_literal", row.reference);
    const double rmse = metric(a, "rmse_m");
    os << "| " << row.label << " | " << num(row.rmse_column_um, "%.4g") << " | " << num(row.max_error_um, "%.4g") << " | "
       << num(rmse, "%.3g", 1e6) << " | " << num(rmse * rmse * 1e12, "%.3g") << " | "
       << num(metric(a, "max_abs_error_m"), "%.3g", 1e6) << " | " << num(metric(b, "rmse_m"), "%.3g", 1e6) << " | "
       << num(metric(b, "max_abs_error_m"), "%.3g", 1e6) << " |\n";
  }
}

// The differences in the model: Table 1's reading, the errata, the settling time, the units
// of Table 4. `step1`: li2014's 1 µm step.
void write_model_differences(std::ostream& os, const Run* step1) {
  os << R"(
## What differs, and why

**Table 1's reading.** Read literally, ξ = 1.2315e4 is not a damping ratio one meets: the
poles are ≈ −49.6 and ≈ −3.0e10 1/s. With Table 2's gains that loop crawls (the literal
column above). Read as the coefficients 2ξωn and ωn², the poles are ≈ −100 and ≈ −12 215 1/s
and the loop settles in a fraction of a millisecond, the paper's order of magnitude. ctrlbench
ships both (`li2014`, `li2014_literal`); only the coefficient reading is consistent with the
paper's results, so it is the default.

**The errata of eq. (9) and (12).** As printed, e = ė01 + k0·e02 with ė02 = e01 makes
e = e0 + k0·∬e0, so the sliding surface e = 0 is an undamped oscillation of e0 at
√k0 ≈ 158 rad/s, and eq. (12) drops the k0 term of ṡ. The "as printed" column shows the
result: the step is not reached within 5 ms. The consistent reading, e = e0 + k0·∫e0 with
k0·ė0 in A, is ctrlbench's `tsm_smdo` (design.md §6).

**Settling time.** The paper reports 1.40 ms for 1 µm; ctrlbench's li2014 settles in
)" << settling(metric(step1, "settling_time_s"))
     << R"( with the same gains. With the coefficient reading the closed loop is set by k0
(e decays like e^(−k0·t) once s = 0, and e0 with it): ln(100)/k0 = 0.184 ms. The paper's
figure is seven times that; its settling times also fall with the step height (1.40 → 0.87
ms), which a loop that is linear once s = 0 does not do. What the paper simulated to get them
is not recoverable from the text: its period, integrator and initial conditions are not given.

**Table 4's "RMSE" column is a mean square error.** Its entries are close to half the square
of the max error beside them (5 Hz: (2.1021e-4)²/2 = 2.2e-8 against 1.3791e-8; 100 Hz:
0.0515²/2 = 1.3e-3 against 0.0012), which is what the mean of e² over a sinusoidal error
gives: the column is in µm², not µm. ctrlbench prints both its RMSE and its MSE.

)";
}

// The differences in the simulation: the sine errors, the period, what the paper leaves out.
void write_simulation_differences(std::ostream& os, const Report& r, const Run* step1) {
  const Run* s20 = find(r, "tsm_smdo", "li2014", "sine_20hz");
  os << R"(**Sine errors.** ctrlbench's tracking errors are orders of magnitude below the paper's
(20 Hz: max )" << num(metric(s20, "max_abs_error_m"), "%.3g µm", 1e6)
     << R"( against ±0.0019 µm). The error is dominated by the first samples: the sine starts
at r = 0 with ṙ(0) = 2π·f·2 µm while the plant is at rest. The exact discretisation, the
exact velocity and the 10 ns period leave nothing else; the paper's larger errors are
consistent with a coarser simulation (a variable-step solver's tolerance, a longer period),
which it does not describe.

**The period.** Table 2's gains (k1 = k2 = 1.5e7) need a short control period. Sampled at
Ts with u held, the reaching law ṡ = −k1·s − k2·sig(s)^½ cannot hold s = 0: it settles on a
period-2 cycle ±(k2·Ts/(2 − k1·Ts))², 6.6e-3 at 10 ns, so u alternates every sample (u_max
)" << num(metric(step1, "u_max_abs_v"), "%.3g V")
     << R"( on the 1 µm step, u_rms )" << num(metric(step1, "u_rms_v"), "%.3g V")
     << R"(), and the loop is unstable once k1·Ts > 2, Ts > 1.3e-7 s. The paper's
"chattering-free" control holds for the position, not for the voltage of a sampled
implementation. The position hides the cycle well: in ctrlbench the step metrics barely
move up to 1e-7 s, while the sine errors grow steeply with the period. To see it, run the
suite with another `sim.dt_s`.

**What the paper leaves out**, and what ctrlbench assumes: d (taken = k, m/V); Δ of eq. (14)
(1e-9 m); the initial state (at rest, h = 0); the sine's phase and offset (r = 2 µm·sin 2πft);
the integrator and the period (exact discretisation, 1e-8 s); voltage and sensor limits
(none, as in the paper: the paper bounds neither, and its gains ask for hundreds of kilovolts).
)";
}

}  // namespace

void write_reproduction(std::ostream& os, const Report& r, const std::string& report_path) {
  const Run* probe = find(r, "tsm_smdo", "li2014", "step_1um");
  if (!probe || !find(r, "tsm_smdo", "li2014_literal", "step_1um")) {
    throw std::runtime_error(report_path + ": no tsm_smdo runs on li2014 and li2014_literal; run the "
                             "`reproduction` suite (ctrlbench run reproduction)");
  }
  write_header(os, r, *probe);
  write_table3(os, r);
  write_table4(os, r);
  write_model_differences(os, probe);
  write_simulation_differences(os, r, probe);
}

}  // namespace ctrlbench::report
