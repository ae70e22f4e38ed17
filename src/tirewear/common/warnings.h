#pragma once
// Warnings, defined once: everything a run notices but survives (saturated slip solves, table
// values held at their end, wheel lift, end of tread, anything clamped) is added to one
// WarningList. summary.json writes it as a `warnings` list, and the command line prints a short
// summary on stdout. Later features add codes here rather than inventing their own reports.
//
// A warning is identified by (code, where): repeats of it are counted, not listed; the message
// kept is the first one, and `worst` keeps the largest magnitude seen (e.g. the largest force
// shortfall in N), NaN where the code has no magnitude.

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace tirewear::common {

struct Warning {
  std::string code;     ///< stable identifier, e.g. "slip_saturated" (snake_case)
  std::string where;    ///< what it applies to: "phase 'run1', tire 'rear_left'", a key, ...
  std::string message;  ///< one sentence for a person, units stated
  std::int64_t count = 0;
  double worst = std::numeric_limits<double>::quiet_NaN();  ///< largest magnitude seen
};

class WarningList {
 public:
  /// Adds one occurrence (count += n); the first message of a (code, where) pair is kept.
  void Add(const std::string& code, const std::string& where, const std::string& message,
           double magnitude = std::numeric_limits<double>::quiet_NaN(), std::int64_t n = 1) {
    for (Warning& w : items_) {
      if (w.code == code && w.where == where) {
        w.count += n;
        if (!std::isnan(magnitude) && !(std::abs(magnitude) <= std::abs(w.worst))) {
          w.worst = magnitude;
        }
        return;
      }
    }
    items_.push_back(Warning{code, where, message, n, magnitude});
  }
  void Merge(const WarningList& other) {
    for (const Warning& w : other.items_) Add(w.code, w.where, w.message, w.worst, w.count);
  }
  const std::vector<Warning>& items() const { return items_; }
  bool empty() const { return items_.empty(); }

 private:
  std::vector<Warning> items_;  // in order of first occurrence (deterministic)
};

}  // namespace tirewear::common
