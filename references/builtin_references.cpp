#include "references/builtin_references.hpp"

#include <string>

#include "references/approach.hpp"
#include "references/waveforms.hpp"

namespace ctrlbench {
namespace {

// approach_s and settle_s: reach the reference's start from rest first (references/approach.hpp).
ParamSpecs approachable(ParamSpecs specs) {
  specs.push_back(ParamSpec::number("approach_s", 0.0, "s", Range::non_negative(),
                                    "minimum-jerk move from 0 to the start first (metrics begin after it)"));
  specs.push_back(ParamSpec::number("settle_s", 0.0, "s", Range::non_negative(),
                                    "then hold the start this long before the reference runs"));
  return specs;
}

std::unique_ptr<Reference> approached(std::unique_ptr<Reference> inner, const ParamValues& p) {
  const double approach = p.number("approach_s");
  const double settle = p.number("settle_s");
  if (approach == 0.0 && settle == 0.0) return inner;
  return std::make_unique<ApproachedReference>(std::move(inner), approach, settle);
}

}  // namespace

void register_builtin_references(ReferenceRegistry& registry) {
  registry.add({"step", "step, optionally smoothed (minimum-jerk rise), from an offset",
                approachable({ParamSpec::number("amplitude_m", 1e-6, "m", Range::any(), "step height"),
                              ParamSpec::number("start_s", 0.0, "s", Range::non_negative(), "step instant"),
                              ParamSpec::number("smoothing_s", 0.0, "s", Range::non_negative(),
                                                "rise time of a minimum-jerk step (0: ideal step)"),
                              ParamSpec::number("duration_s", 5e-3, "s", Range::positive(), "run length"),
                              ParamSpec::number("offset_m", 0.0, "m", Range::any(), "level before the step"),
                              ParamSpec::number("settle_band_m", 0.0, "m", Range::non_negative(),
                                                "absolute settling band for settling_time_band_s (0: none)")}),
                [](const ParamValues& p) {
                  return approached(std::make_unique<StepReference>(p.number("amplitude_m"), p.number("start_s"),
                                                                    p.number("smoothing_s"), p.number("duration_s"),
                                                                    p.number("offset_m"), p.number("settle_band_m")),
                                    p);
                }});
  registry.add({"hold", "a constant position: positioning noise, disturbance rejection",
                approachable({ParamSpec::number("level_m", 50e-6, "m", Range::any(), "position held"),
                              ParamSpec::number("duration_s", 0.05, "s", Range::positive(), "hold length")}),
                [](const ParamValues& p) {
                  return approached(std::make_unique<HoldReference>(p.number("level_m"), p.number("duration_s")), p);
                }});
  registry.add({"sine", "sine wave",
                approachable({ParamSpec::number("peak_to_peak_m", 4e-6, "m", Range::non_negative(), "peak-to-peak amplitude"),
                 ParamSpec::number("frequency_hz", 10.0, "Hz", Range::positive(), "frequency"),
                 ParamSpec::number("offset_m", 0.0, "m", Range::any(), "mean value"),
                 ParamSpec::number("phase_rad", 0.0, "rad", Range::any(), "phase at t = 0"),
                 ParamSpec::number("periods", 2.0, "", Range::positive(), "run length in periods")}),
                [](const ParamValues& p) {
                  return approached(std::make_unique<SineReference>(p.number("peak_to_peak_m"), p.number("frequency_hz"),
                                                                    p.number("offset_m"), p.number("phase_rad"),
                                                                    p.number("periods")),
                                    p);
                }});
  registry.add({"staircase", "staircase of equal stairs, the first at t = 0",
                {ParamSpec::number("stair_m", 1e-8, "m", Range::any(), "stair height"),
                 ParamSpec::number("dwell_s", 0.01, "s", Range::positive(), "time on each stair"),
                 ParamSpec::integer("count", 100, Range::closed(1, 1e9), "number of stairs")},
                [](const ParamValues& p) {
                  return std::make_unique<StaircaseReference>(p.number("stair_m"), p.number("dwell_s"),
                                                              static_cast<int>(p.integer("count")));
                }});
  registry.add({"triangle", "triangle wave starting at the offset, rising",
                approachable({ParamSpec::number("peak_to_peak_m", 4e-6, "m", Range::non_negative(), "peak-to-peak amplitude"),
                 ParamSpec::number("frequency_hz", 10.0, "Hz", Range::positive(), "frequency"),
                 ParamSpec::number("offset_m", 0.0, "m", Range::any(), "mean value"),
                 ParamSpec::number("periods", 2.0, "", Range::positive(), "run length in periods")}),
                [](const ParamValues& p) {
                  return approached(std::make_unique<TriangleReference>(p.number("peak_to_peak_m"),
                                                                        p.number("frequency_hz"), p.number("offset_m"),
                                                                        p.number("periods")),
                                    p);
                }});
  registry.add({"stepped_sine", "stepped sine on a log grid of frequencies: closed-loop frequency response",
                approachable({ParamSpec::number("peak_to_peak_m", 1e-6, "m", Range::positive(), "peak-to-peak amplitude"),
                              ParamSpec::number("offset_m", 0.0, "m", Range::any(), "operating point"),
                              ParamSpec::number("f_min_hz", 10.0, "Hz", Range::positive(), "lowest frequency"),
                              ParamSpec::number("f_max_hz", 1000.0, "Hz", Range::positive(), "highest frequency"),
                              ParamSpec::integer("points", 10, Range::closed(1, 1000), "frequencies, log-spaced"),
                              ParamSpec::number("band_f_min_hz", 0.0, "Hz", Range::non_negative(),
                                                "a band of evenly spaced extra frequencies from here (around "
                                                "a resonance, where a log grid misses the peak)"),
                              ParamSpec::number("band_f_max_hz", 0.0, "Hz", Range::non_negative(), "to here"),
                              ParamSpec::integer("band_points", 0, Range::closed(0, 1000),
                                                 "frequencies in the band (0: none)"),
                              ParamSpec::number("settle_periods", 3.0, "", Range::non_negative(),
                                                "periods left to settle at each frequency"),
                              ParamSpec::number("settle_min_s", 0.0, "s", Range::non_negative(),
                                                "and at least this long (slow loops at high frequencies)"),
                              ParamSpec::integer("measure_periods", 2, Range::closed(1, 1e6),
                                                 "whole periods measured at each frequency")}),
                [](const ParamValues& p) {
                  const SteppedSineGrid grid{p.number("f_min_hz"), p.number("f_max_hz"),
                                             static_cast<int>(p.integer("points")), p.number("band_f_min_hz"),
                                             p.number("band_f_max_hz"), static_cast<int>(p.integer("band_points"))};
                  return approached(std::make_unique<SteppedSineReference>(
                                        p.number("peak_to_peak_m"), p.number("offset_m"), grid,
                                        p.number("settle_periods"), p.number("settle_min_s"),
                                        static_cast<int>(p.integer("measure_periods"))),
                                    p);
                }});
  registry.add({"chirp", "linear chirp from f0 to f1",
                approachable({ParamSpec::number("peak_to_peak_m", 4e-6, "m", Range::non_negative(), "peak-to-peak amplitude"),
                 ParamSpec::number("f0_hz", 1.0, "Hz", Range::non_negative(), "start frequency"),
                 ParamSpec::number("f1_hz", 100.0, "Hz", Range::non_negative(), "end frequency"),
                 ParamSpec::number("offset_m", 0.0, "m", Range::any(), "mean value"),
                 ParamSpec::number("duration_s", 0.1, "s", Range::positive(), "sweep length")}),
                [](const ParamValues& p) {
                  return approached(std::make_unique<ChirpReference>(p.number("peak_to_peak_m"), p.number("f0_hz"),
                                                                     p.number("f1_hz"), p.number("offset_m"),
                                                                     p.number("duration_s")),
                                    p);
                }});

  // The paper's Section 4.
  for (int um = 1; um <= 4; ++um) {
    registry.add_preset("step", "step_" + std::to_string(um) + "um",
                        std::to_string(um) + " um step, 5 ms (Table 3, Figure 2)",
                        {{"amplitude_m", um * 1e-6}, {"duration_s", 5e-3}});
  }
  for (int hz : {5, 10, 20, 50, 100}) {
    registry.add_preset("sine", "sine_" + std::to_string(hz) + "hz",
                        std::to_string(hz) + " Hz sine, 4 um peak-to-peak, two periods (Table 4)",
                        {{"peak_to_peak_m", 4e-6}, {"frequency_hz", hz}, {"periods", 2.0}});
  }
  registry.add_preset("staircase", "stair_100x10nm", "100 stairs of 10 nm, 10 ms each (Figure 5(a)-(b))",
                      {{"stair_m", 1e-8}, {"dwell_s", 0.01}, {"count", 100}});
  registry.add_preset("staircase", "stair_1000x1nm", "1000 stairs of 1 nm, 10 ms each (Figure 5(c)-(d))",
                      {{"stair_m", 1e-9}, {"dwell_s", 0.01}, {"count", 1000}});
}

}  // namespace ctrlbench
