#pragma once
// gtest prints a scoped enum as its bytes: these print a failed expectation's verdict, kind or
// rule in the words of the gate's outputs.
#include <ostream>

#include "compare/compare.hpp"

namespace ctrlbench::report {

inline void PrintTo(Verdict v, std::ostream* os) { *os << to_string(v); }
inline void PrintTo(Kind k, std::ostream* os) { *os << to_string(k); }
inline void PrintTo(AccuracyRule r, std::ostream* os) { *os << to_string(r); }

}  // namespace ctrlbench::report
