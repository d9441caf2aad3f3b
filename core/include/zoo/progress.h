#pragma once
// Progress reporting and cancellation for long operations (weights, export, batch work).
#include <functional>
#include <string_view>

#include "zoo/error.h"

namespace zoo {

/// Called with a fraction in [0, 1] and a short stage name ("factorising", "bone 3/28", ...).
/// Returning false asks the operation to stop; it then throws zoo::Cancelled at the next check.
using ProgressCallback = std::function<bool(double fraction, std::string_view stage)>;

/// Reports progress if a callback is set; throws Cancelled if the callback asks to stop.
inline void report_progress(const ProgressCallback& cb, double fraction, std::string_view stage) {
  if (cb && !cb(fraction, stage)) throw Cancelled();
}

}  // namespace zoo
