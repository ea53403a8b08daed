// numpy input for the Python module: demonstrations as the CSV text the one reader checks
// (docs/python.md), and measured poses, with messages naming the array, the row and the field.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "incontact/types.hpp"

namespace incontact::python {

namespace py = pybind11;

// The demonstration `index` (an (n, 11|14) array or a dict of t, position, quaternion, force
// [, torque]) as CSV text with 17 significant digits, which the reader parses back to the same
// doubles. Throws ValueError/TypeError naming "demonstration INDEX" and the field.
std::string demo_csv_text(const py::handle& demo, int index, bool& wrench);

// "demonstration 2:5:17: column fx: ..." (the reader's FILE:LINE:COLUMN) as
// "demonstration 2: row 3: column fx: ..." (rows of the array, from 0).
std::string rows_of_message(const std::string& message);

// Poses (an (n, 7) array x, y, z, qw, qx, qy, qz, or a dict with position and quaternion):
// finite, unit quaternions within `tolerance`, at least one. Throws ValueError naming the row.
// With a force (fx, fy, fz: a dict's force and torque fields, or 10 / 13 columns) the measured
// wrench of each row goes to `wrenches` (zeros where absent): the contact options read it.
std::vector<Pose<double>> poses_of(const py::handle& poses, double tolerance,
                                   std::vector<Vec<double, 6>>* wrenches = nullptr);
Pose<double> pose_of(const py::handle& pose, double tolerance);
// A measured wrench (3 or 6 finite values), or zeros for None.
Vec<double, 6> wrench_of(const py::handle& wrench);

}  // namespace incontact::python
