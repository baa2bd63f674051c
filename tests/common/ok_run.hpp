#pragma once
// A run of `controller` on li2014 under step_1um, ok, with no parameters: what a test of the
// report layer fills in with the metrics, samples or timing it is about.
#include <string>

#include "results/report.hpp"

namespace ctrlbench::report::testing {

inline Run ok_run(const std::string& controller) {
  Run r;
  r.id = controller + "/li2014/step_1um";
  r.controller = controller;
  r.plant = "li2014";
  r.reference = "step_1um";
  r.params = {{"controller", nlohmann::json::object()}};
  r.status = "ok";
  return r;
}

}  // namespace ctrlbench::report::testing
