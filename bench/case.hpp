#pragma once
/// @file
/// A case assembled, in one place for everything that runs one (the runner, its Monte Carlo
/// samples and timing replay, the instruction counts, shards): the parameters its entries give
/// each component, its run's identity, and the components built from them.

#include <memory>

#include <nlohmann/json.hpp>

#include "bench/suite.hpp"
#include "framework/registries.hpp"
#include "results/report.hpp"

namespace ctrlbench {

/// The parameters a case gives its controller, plant and reference: each entry's, with
/// `shortened` applied unless `full`, and the suite's integrator for a plant that names none.
struct CaseParams {
  nlohmann::json controller, plant, reference;
};
CaseParams case_params(const Suite& s, const Case& c, bool full);

/// The case's components, made by the registries' factories from `p` (which validate it: a
/// ConfigError names the field), in the order plant, controller, reference.
struct CaseObjects {
  std::unique_ptr<SampledPlant> plant;
  std::unique_ptr<Controller> controller;
  std::unique_ptr<Reference> reference;
};
CaseObjects build_case(const Suite& s, const Case& c, const Registries& reg, const CaseParams& p);

/// A run of the case with its identity filled in (id, registered names, seed, period) and
/// nothing run yet.
report::Run case_run(const Suite& s, const Case& c);

/// `p` validated, with every default filled in, as a report records it:
/// {"controller": {...}, "plant": {...}, "reference": {...}}.
nlohmann::json resolved_params(const Suite& s, const Case& c, const Registries& reg, const CaseParams& p);

}  // namespace ctrlbench
