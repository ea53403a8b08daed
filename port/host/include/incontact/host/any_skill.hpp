// Host tools run models of any shape. AnySkill hides the compile-time SkillSpec behind one
// interface; each supported (force dimension, states) pair is compiled once, in its own
// translation unit (port/host/src/any_skill_spec.cpp.in), and shared by every user.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "incontact/skill_controller.hpp"

namespace incontact::host {

inline constexpr int kMaxStates = 20;
// The duration capacity for N states: the largest whose N x TMax double table stays within
// Eigen's fixed-size object limit (128 KiB); it holds t_max = 2 ceil(T / N) (eq. 3) for
// demonstrations up to about 80 s at 100 Hz.
constexpr int duration_capacity(int states) { return 16384 / states; }

// One step's output, as SkillStep<Spec> (skill_controller.hpp) with the belief of any length:
// reserved for the largest model on construction, so that stepping into it does not allocate.
struct AnySkillStep {
  AnySkillStep() { belief.reserve(kMaxStates); }
  ImpedanceCommand<double> command{};
  Vec<double, 6> force = Vec<double, 6>::Zero();  // f*, SkillStep::force (zero beyond the model's axes)
  std::vector<double> belief;
  std::uint8_t status = step_status::not_ready;
};

// A loaded model's parameters with run-time sizes (N states, D = ObsDim, F force axes), for
// tools that show them (the Python module): each matrix column-major as Eigen stores it.
struct ModelParameters {
  int states = 0, obs_dim = 0, force_dim = 0, t_max = 0;
  double period = 0;
  std::vector<double> initial;              // pi, N
  std::vector<double> transition;           // A, N x N, A(j, i) = a_ji
  std::vector<double> mean;                 // D x N, column i = mu_i
  std::vector<double> covariance;           // N matrices D x D
  std::vector<double> duration_mean;        // N, steps
  std::vector<double> duration_variance;    // N, steps^2
  std::vector<double> contact;              // F x 4: phi, lambda, mu_F, sigma_F (eq. 15-17)
  std::vector<double> contact_probability;  // eta, F x N (eq. 19)
  std::vector<double> touch_expectation;    // tau, F x N (docs/method.md, "Measured contact")
  std::vector<double> stiffness_min, stiffness_max, damping;  // 6 each
};

class AnySkill {
 public:
  virtual ~AnySkill() = default;
  virtual int states() const = 0;
  virtual int force_dim() const = 0;
  virtual bool reset(const Pose<double>& measured) = 0;
  // measured: the pose; wrench: the measured wrench [f; t] in the base frame (SkillController::step).
  virtual void step(const Pose<double>& measured, const Vec<double, 6>& wrench, AnySkillStep& out) = 0;
  void step(const Pose<double>& measured, AnySkillStep& out) { step(measured, Vec<double, 6>::Zero().eval(), out); }
  // The model as loaded (for reports: means, contact model, eta).
  virtual double period() const = 0;
  virtual int t_max() const = 0;
  // The demonstrated wrench envelope the limits bound F_cmd to
  // (port::demonstrated_wrench_envelope).
  virtual void wrench_envelope(Eigen::Matrix<double, 6, 1>& low, Eigen::Matrix<double, 6, 1>& high) const = 0;
  virtual void parameters(ModelParameters& out) const = 0;
};

// Loads a model file; on failure returns null and error is "PATH: line L: field ...".
std::unique_ptr<AnySkill> load_skill(const std::string& path, const SkillOptions& options, std::string& error);
std::unique_ptr<AnySkill> load_skill_text(const std::string& name, const std::string& text,
                                          const SkillOptions& options, std::string& error);

}  // namespace incontact::host
