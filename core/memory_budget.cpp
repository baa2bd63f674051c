#include "core/memory_budget.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>

namespace ctrlbench {
namespace {

// The room left under `resource`'s soft limit, given what this process already uses of it.
double room_under(int resource, double used) {
  struct rlimit l {};
  if (::getrlimit(resource, &l) != 0 || l.rlim_cur == RLIM_INFINITY) return 1e300;
  return std::max(0.0, static_cast<double>(l.rlim_cur) - used);
}

}  // namespace

double memory_available_bytes() {
  const double page = static_cast<double>(::sysconf(_SC_PAGESIZE));
  // /proc/self/statm: total program size, resident, shared, text, lib, data (+stack), dirty; in pages.
  double size = 0, resident = 0, shared = 0, text = 0, lib = 0, data = 0;
  std::ifstream("/proc/self/statm") >> size >> resident >> shared >> text >> lib >> data;
  const double physical = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * page;
  return std::min({physical - resident * page, room_under(RLIMIT_AS, size * page), room_under(RLIMIT_DATA, data * page)});
}

}  // namespace ctrlbench
