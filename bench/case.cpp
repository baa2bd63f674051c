#include "bench/case.hpp"

#include "framework/params.hpp"

namespace ctrlbench {

CaseParams case_params(const Suite& s, const Case& c, bool full) {
  CaseParams p{effective_params(s.controllers[c.controller], full), effective_params(s.plants[c.plant], full),
               effective_params(s.references[c.reference], full)};
  if (!s.sim.integrator.empty() && !p.plant.contains("integrator")) p.plant["integrator"] = s.sim.integrator;
  return p;
}

CaseObjects build_case(const Suite& s, const Case& c, const Registries& reg, const CaseParams& p) {
  CaseObjects o;
  o.plant = reg.plants.create(s.plants[c.plant].name, p.plant);
  o.controller = reg.controllers.create(s.controllers[c.controller].name, p.controller);
  o.reference = reg.references.create(s.references[c.reference].name, p.reference);
  return o;
}

report::Run case_run(const Suite& s, const Case& c) {
  report::Run run;
  run.id = c.id;
  run.controller = s.controllers[c.controller].name;
  run.plant = s.plants[c.plant].name;
  run.reference = s.references[c.reference].name;
  run.seed = c.seed;
  run.dt_s = s.sim.dt_s;
  return run;
}

nlohmann::json resolved_params(const Suite& s, const Case& c, const Registries& reg, const CaseParams& p) {
  const auto resolved = [](const auto& registry, const std::string& name, const nlohmann::json& params) {
    return validate_params(registry.get(name).specs, params, name).to_json();
  };
  return {{"controller", resolved(reg.controllers, s.controllers[c.controller].name, p.controller)},
          {"plant", resolved(reg.plants, s.plants[c.plant].name, p.plant)},
          {"reference", resolved(reg.references, s.references[c.reference].name, p.reference)}};
}

}  // namespace ctrlbench
