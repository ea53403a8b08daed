// A project outside the tree that uses the installed library: one state, one step.
#include <cstdio>

#include "incontact/skill_controller.hpp"

int main() {
  using Spec = incontact::SkillSpec<double, 1, 10>;
  incontact::Model<Spec> m;
  m.t_max = 10;
  m.initial << 1.0;
  m.mean.setZero();
  m.mean(Spec::Layout::orientation, 0) = 1.0;
  m.mean(Spec::Layout::velocity + 2, 0) = -0.05;  // moving down at 5 cm/s
  m.covariance[0] = Eigen::Matrix<double, Spec::ObsDim, Spec::ObsDim>::Identity() * 1e-4;
  m.duration_mean << 5.0;
  m.duration_variance << 4.0;
  m.stiffness_max << 2000, 2000, 2000, 200, 200, 200;
  incontact::SkillController<Spec> c;
  const incontact::ModelCheck check = c.load(m);
  if (!check.ok()) {
    std::printf("consumer: model refused: %s\n", incontact::to_string(check.error));
    return 1;
  }
  incontact::Pose<double> pose;
  c.reset(pose);
  const incontact::SkillStep<Spec> step = c.step(pose);
  const incontact::ImpedanceCommand<double>& cmd = step.command;
  std::printf("consumer: commanded z %.6f m, stiffness z %.1f N/m\n", cmd.pose.position.z(), cmd.stiffness.z());
  return (step.status == incontact::step_status::ok && cmd.pose.position.z() < -4e-4 && cmd.pose.position.z() > -6e-4)
             ? 0
             : 1;
}
