#include "zoo/export_range.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "zoo/error.h"

namespace zoo {

namespace {
double scale_of(double metres_per_unit) { return std::max(1.0, std::abs(metres_per_unit)); }
}  // namespace

Eigen::Index first_row_beyond_export_range(const Eigen::Ref<const Eigen::MatrixXd>& values, double metres_per_unit) {
  const double limit = kMaxExportMetres / scale_of(metres_per_unit);
  for (Eigen::Index r = 0; r < values.rows(); ++r)
    for (Eigen::Index c = 0; c < values.cols(); ++c)
      if (!(std::abs(values(r, c)) <= limit)) return r;  // NaN fails the comparison
  return -1;
}

std::string export_range_fault(const Eigen::Ref<const Eigen::MatrixXd>& values, Eigen::Index row,
                               double metres_per_unit) {
  if (!values.row(row).allFinite()) return "is not finite";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", values.row(row).cwiseAbs().maxCoeff() * scale_of(metres_per_unit));
  return std::string("reaches ") + buf + " m, beyond the ±1e15 m that a file can hold as finite float32";
}

void check_export_range(const Eigen::Ref<const Eigen::MatrixXd>& values, double metres_per_unit,
                        const std::string& what) {
  const Eigen::Index r = first_row_beyond_export_range(values, metres_per_unit);
  if (r >= 0) throw InvalidInput(what + " " + export_range_fault(values, r, metres_per_unit));
}

}  // namespace zoo
