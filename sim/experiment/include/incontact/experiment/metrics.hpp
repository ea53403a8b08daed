// Reproduction errors against the (non-aligned) demonstrations, as in the paper's Tables I-II.
// For each demonstration d with T_d samples and the reproduction with T_r command periods,
// over the common length L_d = min(T_d, T_r), sample k at t = k * period in both:
//   position    e_d = sqrt(1/L_d sum_k |x_r(k) - x_d(k)|^2)                     (m, Euclidean)
//   orientation e_d = sqrt(1/L_d sum_k theta_k^2), theta_k = 2 acos|<q_r, q_d>| (deg)
//   force       e_d = sqrt(1/L_d sum_k |f_r(k) - f_d(k)|^2)                     (N, 3 forces)
// and the reported RMSE is the mean of e_d over the D demonstrations. The reproduction's
// values are the measured ones (pose by forward kinematics, force at the F/T sensor).
#pragma once

#include <string>
#include <vector>

#include "incontact/experiment/closed_loop.hpp"

namespace incontact::experiment {

struct DemoSample {
  sim::Vec3 position;
  Eigen::Vector4d orientation;
  sim::Vec3 force;
};
using DemoTrace = std::vector<DemoSample>;

// Reads a demonstration CSV (docs/demo-format.md: t,x,y,z,qw,qx,qy,qz,fx,fy,fz[,tx,ty,tz]).
bool read_demo(const std::string& path, DemoTrace& out, std::string& error);

struct Errors {
  double position = 0;     // m
  double orientation = 0;  // deg
  double force = 0;        // N
};

Errors reproduction_errors(const std::vector<TraceRow>& run, const std::vector<DemoTrace>& demos);

// Angle between two unit quaternions (either sign), rad.
double quaternion_angle(const Eigen::Vector4d& a, const Eigen::Vector4d& b);

}  // namespace incontact::experiment
