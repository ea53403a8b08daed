// CSV output of the simulator: demonstrations (the learning issue's format) and open-loop
// simulation recordings. Numbers are written in the shortest form that parses back to the
// same double (incontact/number_text.hpp), so files round-trip bit for bit.
#pragma once

#include <string>
#include <vector>

#include "incontact/sim/arm_model.hpp"
#include "incontact/types.hpp"

namespace incontact::sim {

// One 100 Hz demonstration sample: t = k * 0.01 s, TCP pose, and the tool's wrench on the
// environment (base frame; torque about the TCP).
struct DemoSample {
  double t = 0;
  Pose<double> pose;
  Vec6 wrench = Vec6::Zero();
};

// Header `t,x,y,z,qw,qx,qy,qz,fx,fy,fz` (+ `,tx,ty,tz` when with_torque).
bool write_demonstration_csv(const std::string& path, const std::vector<DemoSample>& samples,
                             bool with_torque, std::string& error);

// Appends the shortest round-trip text of v.
void append_number(std::string& out, double v);

}  // namespace incontact::sim
