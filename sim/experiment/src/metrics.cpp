#include "incontact/experiment/metrics.hpp"

#include <algorithm>
#include <cmath>

#include "incontact/host/csv.hpp"

namespace incontact::experiment {

bool read_demo(const std::string& path, DemoTrace& out, std::string& error) {
  host::CsvTable table;
  if (!host::read_numeric_csv(path, table, error)) return false;
  const char* names[] = {"x", "y", "z", "qw", "qx", "qy", "qz", "fx", "fy", "fz"};
  int col[10];
  for (int i = 0; i < 10; ++i) {
    col[i] = table.column(names[i]);
    if (col[i] < 0) {
      error = path + ":1: missing column '" + names[i] + "'";
      return false;
    }
  }
  out.clear();
  for (const auto& row : table.rows) {
    auto v = [&](int i) { return row[static_cast<std::size_t>(col[i])]; };
    out.push_back({sim::Vec3(v(0), v(1), v(2)), Eigen::Vector4d(v(3), v(4), v(5), v(6)), sim::Vec3(v(7), v(8), v(9))});
  }
  if (out.empty()) {
    error = path + ": no samples";
    return false;
  }
  return true;
}

double quaternion_angle(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  const double c = std::min(1.0, std::abs(a.normalized().dot(b.normalized())));
  return 2.0 * std::acos(c);
}

Errors reproduction_errors(const std::vector<TraceRow>& run, const std::vector<DemoTrace>& demos) {
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  Errors mean;
  if (demos.empty() || run.empty()) return mean;
  for (const DemoTrace& demo : demos) {
    const std::size_t length = std::min(demo.size(), run.size());
    double p = 0, o = 0, f = 0;
    for (std::size_t k = 0; k < length; ++k) {
      const TraceRow& r = run[k];
      p += (r.measured.position - demo[k].position).squaredNorm();
      const double angle = quaternion_angle(r.measured.orientation, demo[k].orientation) * kDeg;
      o += angle * angle;
      f += (r.measured_wrench.head<3>() - demo[k].force).squaredNorm();
    }
    const double n = static_cast<double>(length);
    mean.position += std::sqrt(p / n);
    mean.orientation += std::sqrt(o / n);
    mean.force += std::sqrt(f / n);
  }
  const double d = static_cast<double>(demos.size());
  mean.position /= d;
  mean.orientation /= d;
  mean.force /= d;
  return mean;
}

}  // namespace incontact::experiment
