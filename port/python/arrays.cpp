#include "arrays.hpp"

#include <cmath>
#include <cstdio>

namespace incontact::python {

namespace {

const char* const kColumns[] = {"t", "x", "y", "z", "qw", "qx", "qy", "qz", "fx", "fy", "fz", "tx", "ty", "tz"};

// A real numeric array (float or integer dtype, not bool, complex or object) as float64.
py::array_t<double, py::array::c_style> real_array(const py::handle& value, const std::string& what) {
  if (!py::isinstance<py::array>(value) && !py::isinstance<py::list>(value) && !py::isinstance<py::tuple>(value)) {
    throw py::type_error(what + ": expected a numpy array, not " + std::string(py::str(value.get_type().attr("__name__"))));
  }
  const py::array a = py::array::ensure(value);
  if (!a) throw py::type_error(what + ": not convertible to a numpy array");
  const std::string kind = py::str(a.dtype().attr("kind"));  // not dtype::kind(): GCC 12 -O3 warns in it
  if (kind != "f" && kind != "i" && kind != "u") {
    throw py::type_error(what + ": dtype " + std::string(py::str(a.dtype())) + " is not a real number type");
  }
  return py::array_t<double, py::array::c_style>::ensure(a);
}

void expect_shape(const py::array& a, const std::string& what, py::ssize_t rows, py::ssize_t columns) {
  const bool ok = columns == 0 ? a.ndim() == 1 && a.shape(0) == rows
                               : a.ndim() == 2 && a.shape(0) == rows && a.shape(1) == columns;
  if (ok) return;
  std::string shape = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) shape += (k ? ", " : "") + std::to_string(a.shape(k));
  shape += a.ndim() == 1 ? ",)" : ")";
  throw py::value_error(what + ": shape " + shape + ", expected (" + std::to_string(rows) +
                        (columns ? ", " + std::to_string(columns) : std::string(",")) + ")");
}

void append(std::string& text, double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  text += buffer;
}

void check_pose(const double* v, double tolerance, const std::string& where) {
  static const char* const names[] = {"x", "y", "z", "qw", "qx", "qy", "qz"};
  for (int k = 0; k < 7; ++k) {
    if (!std::isfinite(v[k])) throw py::value_error(where + ": column " + names[k] + ": NaN or infinite value");
  }
  const double norm = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
  if (!(std::fabs(norm - 1.0) <= tolerance)) {
    char text[120];
    std::snprintf(text, sizeof text, ": column qw: quaternion norm %.9g is not 1 (tolerance %g)", norm, tolerance);
    throw py::value_error(where + text);
  }
}

}  // namespace

std::string demo_csv_text(const py::handle& demo, int index, bool& wrench) {
  const std::string name = "demonstration " + std::to_string(index);
  std::vector<py::array_t<double, py::array::c_style>> parts;  // column blocks, in CSV order
  if (py::isinstance<py::dict>(demo)) {
    const py::dict d = py::reinterpret_borrow<py::dict>(demo);
    for (const auto& item : d) {
      const std::string key = py::str(item.first);
      if (key != "t" && key != "position" && key != "quaternion" && key != "force" && key != "torque") {
        throw py::value_error(name + ": unknown field '" + key + "' (t, position, quaternion, force, torque)");
      }
    }
    for (const char* key : {"t", "position", "quaternion", "force"}) {
      if (!d.contains(key)) throw py::value_error(name + ": missing field '" + key + "'");
    }
    const bool torque = d.contains("torque");
    if (index == 0) wrench = torque;
    if (torque != wrench) {
      throw py::value_error(name + (torque ? ": has a torque field, the first demonstration has none"
                                           : ": no torque field, the first demonstration has one"));
    }
    const auto t = real_array(d["t"], name + ": field t");
    const py::ssize_t n = t.ndim() == 1 ? t.shape(0) : -1;
    if (n < 0) expect_shape(t, name + ": field t", 0, 0);
    if (n == 0) throw py::value_error(name + ": empty (no rows)");
    expect_shape(t, name + ": field t", n, 0);
    parts.push_back(t);
    for (const auto& [key, width] : {std::pair<const char*, int>{"position", 3}, {"quaternion", 4}, {"force", 3},
                                     {"torque", 3}}) {
      if (!d.contains(key)) continue;
      const std::string what = name + ": field " + key;
      parts.push_back(real_array(d[key], what));
      expect_shape(parts.back(), what, n, width);
    }
  } else {
    const auto a = real_array(demo, name);
    if (a.ndim() == 2 && a.shape(0) == 0) throw py::value_error(name + ": empty (no rows)");
    const py::ssize_t width = a.ndim() == 2 ? a.shape(1) : -1;
    if (index == 0 && (width == 11 || width == 14)) wrench = width == 14;
    expect_shape(a, name + " (t, x, y, z, qw, qx, qy, qz, fx, fy, fz" + (wrench ? ", tx, ty, tz" : "") + ")",
                 a.ndim() >= 1 ? a.shape(0) : 0, wrench ? 14 : 11);
    parts.push_back(a);
  }
  const int columns = wrench ? 14 : 11;
  std::string text;
  for (int k = 0; k < columns; ++k) text += std::string(k ? "," : "") + kColumns[k];
  text += '\n';
  const py::ssize_t rows = parts[0].shape(0);
  text.reserve(static_cast<std::size_t>(rows) * static_cast<std::size_t>(columns) * 24);
  for (py::ssize_t r = 0; r < rows; ++r) {
    bool first = true;
    for (const auto& p : parts) {
      const py::ssize_t width = p.ndim() == 1 ? 1 : p.shape(1);
      const double* row = p.data() + r * width;
      for (py::ssize_t k = 0; k < width; ++k) {
        if (!first) text += ',';
        first = false;
        append(text, row[k]);
      }
    }
    text += '\n';
  }
  return text;
}

std::string rows_of_message(const std::string& message) {
  // NAME:LINE:COLUMN: TEXT or NAME:LINE: TEXT; NAME contains no ':'.
  const std::size_t a = message.find(':');
  if (a == std::string::npos) return message;
  std::size_t b = a + 1;
  long line = 0;
  while (b < message.size() && message[b] >= '0' && message[b] <= '9') line = line * 10 + (message[b++] - '0');
  if (b == a + 1 || b >= message.size() || message[b] != ':') return message;
  std::size_t c = b + 1;
  while (c < message.size() && message[c] >= '0' && message[c] <= '9') ++c;
  std::size_t rest = c < message.size() && message[c] == ':' && c > b + 1 ? c + 1 : b + 1;
  while (rest < message.size() && message[rest] == ' ') ++rest;
  const std::string where = line >= 2 ? ": row " + std::to_string(line - 2) + ": " : ": ";
  return message.substr(0, a) + where + message.substr(rest);
}

Pose<double> pose_of(const py::handle& pose, double tolerance) {
  const auto a = real_array(pose, "pose (x, y, z, qw, qx, qy, qz)");
  expect_shape(a, "pose (x, y, z, qw, qx, qy, qz)", 7, 0);
  check_pose(a.data(), tolerance, "pose");
  Pose<double> p;
  p.position << a.data()[0], a.data()[1], a.data()[2];
  p.orientation << a.data()[3], a.data()[4], a.data()[5], a.data()[6];
  return p;
}

std::vector<Pose<double>> poses_of(const py::handle& poses, double tolerance, std::vector<Vec<double, 6>>* wrenches) {
  std::vector<py::array_t<double, py::array::c_style>> parts;
  py::ssize_t rows = 0;
  int force_columns = 0;  // after the pose's 7: 0, 3 (force) or 6 (force, torque)
  if (py::isinstance<py::dict>(poses)) {
    const py::dict d = py::reinterpret_borrow<py::dict>(poses);
    for (const char* key : {"position", "quaternion"}) {
      if (!d.contains(key)) throw py::value_error(std::string("poses: missing field '") + key + "'");
    }
    parts.push_back(real_array(d["position"], "poses: field position"));
    rows = parts[0].ndim() == 2 ? parts[0].shape(0) : 0;
    expect_shape(parts[0], "poses: field position", rows, 3);
    parts.push_back(real_array(d["quaternion"], "poses: field quaternion"));
    expect_shape(parts[1], "poses: field quaternion", rows, 4);
    for (const char* key : {"force", "torque"}) {
      if (!d.contains(key) || (key[0] == 't' && force_columns == 0)) continue;
      parts.push_back(real_array(d[key], std::string("poses: field ") + key));
      expect_shape(parts.back(), std::string("poses: field ") + key, rows, 3);
      force_columns += 3;
    }
  } else {
    const char* shape = "poses (x, y, z, qw, qx, qy, qz[, fx, fy, fz[, tx, ty, tz]])";
    parts.push_back(real_array(poses, shape));
    rows = parts[0].ndim() == 2 ? parts[0].shape(0) : 0;
    const py::ssize_t width = parts[0].ndim() == 2 ? parts[0].shape(1) : 0;
    expect_shape(parts[0], shape, rows, width == 10 || width == 13 ? width : 7);
    force_columns = static_cast<int>(width) - 7;
  }
  if (rows == 0) throw py::value_error("poses: empty (no rows)");
  std::vector<Pose<double>> out(static_cast<std::size_t>(rows));
  if (wrenches != nullptr) wrenches->assign(static_cast<std::size_t>(rows), Vec<double, 6>::Zero());
  double v[13];
  for (py::ssize_t r = 0; r < rows; ++r) {
    int k = 0;
    for (const auto& p : parts) {
      for (py::ssize_t c = 0; c < p.shape(1); ++c) v[k++] = p.data()[r * p.shape(1) + c];
    }
    check_pose(v, tolerance, "poses: row " + std::to_string(r));
    out[static_cast<std::size_t>(r)].position << v[0], v[1], v[2];
    out[static_cast<std::size_t>(r)].orientation << v[3], v[4], v[5], v[6];
    for (int c = 0; c < force_columns; ++c) {
      if (!std::isfinite(v[7 + c])) {
        throw py::value_error("poses: row " + std::to_string(r) + ": the wrench is NaN or infinite");
      }
      if (wrenches != nullptr) (*wrenches)[static_cast<std::size_t>(r)](c) = v[7 + c];
    }
  }
  return out;
}

Vec<double, 6> wrench_of(const py::handle& wrench) {
  Vec<double, 6> w = Vec<double, 6>::Zero();
  if (wrench.is_none()) return w;
  const auto a = real_array(wrench, "wrench (fx, fy, fz[, tx, ty, tz])");
  const py::ssize_t n = a.ndim() == 1 ? a.shape(0) : 0;
  expect_shape(a, "wrench (fx, fy, fz[, tx, ty, tz])", n == 6 ? 6 : 3, 0);
  for (py::ssize_t k = 0; k < n; ++k) {
    if (!std::isfinite(a.data()[k])) throw py::value_error("wrench: NaN or infinite");
    w(static_cast<int>(k)) = a.data()[k];
  }
  return w;
}

}  // namespace incontact::python
