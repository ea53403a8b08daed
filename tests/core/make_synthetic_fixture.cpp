// Writes the hand-made press skill used by the demo and the replay golden test:
//   make_synthetic_fixture fixtures/models/synthetic_press.model fixtures/poses/synthetic_press.csv
// Four states, tool pointing down: approach (moving down, free), press (-15 N along z, in
// contact), release, retreat. The pose sequence goes down 10 cm, holds, comes back up.
#include <cstdio>
#include <string>

#include "incontact/model_file.hpp"
#include "incontact/number_text.hpp"

using Spec = incontact::SkillSpec<double, 4, 100>;
using L = Spec::Layout;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: make_synthetic_fixture MODEL_OUT POSES_OUT\n");
    return 2;
  }
  incontact::Model<Spec> m;
  m.period = 0.01;
  m.t_max = 100;
  m.initial << 1, 0, 0, 0;
  m.transition << 0, 1, 0, 0,  //
      0, 0, 1, 0,              //
      0, 0, 0, 1,              //
      0, 0, 0, 0;              // final state
  m.duration_mean << 90, 50, 15, 45;
  m.duration_variance << 100, 60, 16, 60;
  const double z[4] = {0.25, 0.20, 0.205, 0.26};
  const double vz[4] = {-0.1, 0.0, 0.05, 0.1};
  const double fz[4] = {0.0, -15.0, -4.0, 0.0};
  for (int i = 0; i < 4; ++i) {
    auto mu = m.mean.col(i);
    mu.setZero();
    mu.segment<3>(L::position) << 0.5, 0.0, z[i];
    mu.segment<3>(L::velocity) << 0.0, 0.0, vz[i];
    mu.segment<4>(L::orientation) << 0.0, 1.0, 0.0, 0.0;  // tool pointing down
    mu.segment<3>(L::force) << 0.0, 0.0, fz[i];
    auto& s = m.covariance[i];
    s.setZero();
    for (int k = 0; k < 3; ++k) s(L::position + k, L::position + k) = 1e-4;
    s(L::position + 2, L::position + 2) = i == 1 ? 1e-5 : 4e-4;
    for (int k = 0; k < 3; ++k) s(L::velocity + k, L::velocity + k) = 1e-3;
    for (int k = 0; k < 4; ++k) s(L::orientation + k, L::orientation + k) = 1e-4;
    for (int k = 0; k < 4; ++k) s(L::orientation_rate + k, L::orientation_rate + k) = 1e-4;
    for (int k = 0; k < 3; ++k) s(L::force + k, L::force + k) = 1.0;
    s(L::force + 2, L::force + 2) = 4.0;
    // Pressing deeper pushes harder: force z correlates with position z while in contact.
    if (i == 1) s(L::force + 2, L::position + 2) = s(L::position + 2, L::force + 2) = 0.004;
    // Approach: velocity z slows as the tool nears the button.
    if (i == 0) s(L::velocity + 2, L::position + 2) = s(L::position + 2, L::velocity + 2) = 3e-4;
  }
  m.contact[0] = {0.001, 2.0, 5.0, 1.0};
  m.contact[1] = {0.001, 2.0, 5.0, 1.0};
  m.contact[2] = {0.4, 1.0, 14.0, 3.0};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 3; ++j) m.contact_probability(j, i) = m.contact[j].contact_probability(m.mean(L::force + j, i));
  }
  m.stiffness_min.setZero();
  m.stiffness_max << 2000, 2000, 2000, 200, 200, 200;
  m.damping.setConstant(0.7);

  static char text[incontact::model_file_capacity<Spec>()];
  std::size_t size = 0;
  if (!incontact::save_model(m, text, sizeof text, size)) return 1;
  std::FILE* f = std::fopen(argv[1], "wb");
  if (!f) return 1;
  std::fwrite(text, 1, size, f);
  std::fclose(f);

  f = std::fopen(argv[2], "wb");
  if (!f) return 1;
  std::fputs("t,x,y,z,qw,qx,qy,qz\n", f);
  for (int k = 0; k < 200; ++k) {
    const double t = k * 0.01;
    double zk = 0;
    if (t < 1.0) zk = 0.30 - 0.10 * t;             // approach
    else if (t < 1.5) zk = 0.20;                   // press
    else zk = 0.20 + 0.10 * (t - 1.5) / 0.5;       // retreat
    const double v[8] = {t, 0.5, 0.0, zk, 0.0, 1.0, 0.0, 0.0};
    std::string line;
    for (int c = 0; c < 8; ++c) {
      const incontact::NumberText text(v[c]);
      line.append(text.begin(), text.end());
      line += c < 7 ? ',' : '\n';
    }
    std::fputs(line.c_str(), f);
  }
  std::fclose(f);
  return 0;
}
