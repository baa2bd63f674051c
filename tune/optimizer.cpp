#include "tune/optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <map>

#include <nlopt.hpp>

namespace ctrlbench::tune {
namespace {

// The global stage's share of the budget: the local polish gets the last quarter.
constexpr double kGlobalShare = 0.75;
// ISRES's population: NLopt's default, 20·(n + 1), leaves a 400-evaluation budget three
// generations on five parameters; 6·(n + 1) gives it ten, which its self-adapting step
// sizes need to narrow in.
constexpr unsigned kPopulationPerDimension = 6;
// COBYLA's first trust radius, a tenth of every coordinate's range (the unit interval).
constexpr double kLocalInitialStep = 0.1;
// The smallest first step of a restart: a millionth of a coordinate's range.
constexpr double kMinLocalStep = 1e-6;
// Restarts that add no evaluation before the run gives up on filling the budget (NLopt
// asking only for points it has had): a guard against a loop, not an expected path.
constexpr int kMaxIdleRestarts = 3;

nlopt::algorithm algorithm_of(const std::string& name) {
  if (name == "GN_ISRES") return nlopt::GN_ISRES;
  if (name == "GN_ORIG_DIRECT") return nlopt::GN_ORIG_DIRECT;
  if (name == "GN_ORIG_DIRECT_L") return nlopt::GN_ORIG_DIRECT_L;
  return nlopt::LN_COBYLA;
}

bool better(const Evaluation& a, const Evaluation& b) { return a.cost < b.cost; }

class Run {
 public:
  Run(const TuningBlock& block, std::uint64_t seed, const Objective& objective, const OnEvaluation& on)
      : block_(block), seed_(seed), objective_(objective), on_(on) {}

  OptimizerResult go(const std::vector<double>& start) {
    limit_ = 1;
    r_.initial = *evaluate(start);
    const std::size_t n = start.size();
    const long long global_end =
        block_.stages.size() > 1 ? std::max(1LL, std::llround(kGlobalShare * static_cast<double>(block_.budget)))
                                 : block_.budget;
    for (std::size_t i = 0; i < block_.stages.size(); ++i) {
      if (i + 1 == block_.stages.size()) r_.final_stage_begin = block_.stages.size() > 1 ? r_.evaluations : 0;
      stage(block_.stages[i], i + 1 < block_.stages.size() ? global_end : block_.budget, n, seed_, kLocalInitialStep);
    }
    // A stage that stopped early (COBYLA converged, DIRECT finished its division) leaves
    // evaluations: the last stage again, from the best point, with a new seed and, for a
    // local stage, half the first step: COBYLA from an unchanged point with an unchanged step
    // would ask only for points it has had.
    int idle = 0;
    double step = kLocalInitialStep;
    for (unsigned restart = 1; r_.evaluations < block_.budget && idle < kMaxIdleRestarts; ++restart) {
      const long long before = r_.evaluations;
      step = std::max(step / 2, kMinLocalStep);
      stage(block_.stages.back(), block_.budget, n, seed_ + restart, step);
      idle = r_.evaluations == before ? idle + 1 : 0;
    }
    if (r_.evaluations < block_.budget) {
      r_.shortfall = std::to_string(kMaxIdleRestarts) + " restarts of " + block_.stages.back().name +
                     " in a row asked only for points already evaluated";
    }
    return std::move(r_);
  }

 private:
  struct Callback {
    Run* run;
    nlopt::opt* opt;
  };

  const Point& best_start() const { return r_.best ? *r_.best : r_.least_violating; }

  void stage(const Stage& s, long long end, std::size_t n, std::uint64_t seed, double local_step) {
    if (r_.evaluations >= end) return;
    limit_ = end;
    nlopt::opt opt(algorithm_of(s.name), static_cast<unsigned>(n));
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    Callback cb{this, &opt};
    opt.set_min_objective(&Run::objective, &cb);
    opt.add_inequality_mconstraint(&Run::constraints, &cb, std::vector<double>(constraints_, 0.0));
    // NLopt counts the points it asks for again too; the run stops itself at `end`.
    opt.set_maxeval(static_cast<int>(std::min<long long>(4 * (end - r_.evaluations) + 64, 1 << 30)));
    if (s.name == "GN_ISRES") {
      nlopt_srand(static_cast<unsigned long>(seed));
      opt.set_population(static_cast<unsigned>(kPopulationPerDimension * (n + 1)));
    }
    if (!s.global) opt.set_initial_step(local_step);
    std::vector<double> x = best_start().z;
    double f = 0;
    const long long before = r_.evaluations;
    std::string why;
    try {
      why = result_name(opt.optimize(x, f));
    } catch (const nlopt::forced_stop&) {
      why = error_ ? "error" : "budget";
    } catch (const nlopt::roundoff_limited&) {
      why = "roundoff limited";
    } catch (const std::exception& e) {
      why = e.what();
    }
    if (error_) std::rethrow_exception(error_);
    r_.stages.push_back({s.name, r_.evaluations - before, why});
  }

  static std::string result_name(nlopt::result r) {
    switch (r) {
      case nlopt::MAXEVAL_REACHED: return "maxeval";
      case nlopt::XTOL_REACHED: return "xtol reached";
      case nlopt::FTOL_REACHED: return "ftol reached";
      default: return "success";
    }
  }

  // The evaluation at z: from memory, or computed and counted; nullptr once the budget is spent.
  const Point* evaluate(const std::vector<double>& z) {
    if (const auto it = seen_.find(z); it != seen_.end()) return &it->second;
    if (r_.evaluations >= limit_) return nullptr;
    Point p{z, objective_(z), ++r_.evaluations};
    constraints_ = p.eval.g.size();
    if (p.eval.feasible()) {
      const bool first = r_.feasible_evaluations++ == 0;
      r_.lowest_cost = first ? p.eval.cost : std::min(r_.lowest_cost, p.eval.cost);
      r_.highest_cost = first ? p.eval.cost : std::max(r_.highest_cost, p.eval.cost);
    }
    bool improved = false;
    if (p.eval.feasible() && (!r_.best || better(p.eval, r_.best->eval))) {
      r_.best = p;
      r_.curve.emplace_back(p.evaluation, p.eval.cost);
      improved = true;
    }
    if (r_.least_violating.evaluation == 0 || p.eval.less_violating_than(r_.least_violating.eval)) {
      r_.least_violating = p;
      improved = improved || !r_.best;
    }
    const Point& stored = seen_.emplace(z, std::move(p)).first->second;
    if (on_) on_(stored, improved, r_);
    return &stored;
  }

  // NLopt's callbacks: any exception is kept and ends the stage (NLopt would turn it into a
  // bare "nlopt failure").
  static const Point* lookup(unsigned n, const double* x, Callback& cb) {
    try {
      const Point* p = cb.run->evaluate(std::vector<double>(x, x + n));
      if (!p) cb.opt->force_stop();
      return p;
    } catch (...) {
      cb.run->error_ = std::current_exception();
      cb.opt->force_stop();
      return nullptr;
    }
  }
  static double objective(unsigned n, const double* x, double*, void* data) {
    const Point* p = lookup(n, x, *static_cast<Callback*>(data));
    return p ? p->eval.cost : HUGE_VAL;
  }
  static void constraints(unsigned m, double* result, unsigned n, const double* x, double*, void* data) {
    const Point* p = lookup(n, x, *static_cast<Callback*>(data));
    for (unsigned i = 0; i < m; ++i) result[i] = p && i < p->eval.g.size() ? p->eval.g[i] : HUGE_VAL;
  }

  const TuningBlock& block_;
  std::uint64_t seed_;
  const Objective& objective_;
  const OnEvaluation& on_;
  OptimizerResult r_;
  std::map<std::vector<double>, Point> seen_;
  std::size_t constraints_ = 0;
  long long limit_ = 0;
  std::exception_ptr error_;
};

}  // namespace

OptimizerResult optimize(const std::vector<double>& start, const TuningBlock& block, std::uint64_t seed,
                         const Objective& objective, const OnEvaluation& on_evaluation) {
  return Run(block, seed, objective, on_evaluation).go(start);
}

}  // namespace ctrlbench::tune
