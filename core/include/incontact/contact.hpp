// Contact model per force axis (eq. 15-19): an exponential (not in contact) and a Gaussian
// (in contact) mixture over the absolute force |f_j|.
#pragma once

#include <cmath>

namespace incontact {

template <typename Scalar>
struct ContactMixture {
  Scalar phi = Scalar(0);      // weight of the in-contact Gaussian (eq. 17)
  Scalar rate = Scalar(1);     // lambda of the no-contact exponential, 1/N (eq. 15)
  Scalar mean = Scalar(0);     // mu_F of the in-contact Gaussian, N (eq. 16)
  Scalar stddev = Scalar(1);   // sigma_F, N (eq. 16)

  bool valid() const {
    return std::isfinite(phi) && std::isfinite(rate) && std::isfinite(mean) &&
           std::isfinite(stddev) && phi >= Scalar(0) && phi <= Scalar(1) && rate > Scalar(0) &&
           stddev > Scalar(0);
  }

  // log P(F | NC) (eq. 15) for F >= 0.
  Scalar log_no_contact(Scalar force) const { return std::log(rate) - rate * force; }

  // log P(F | C) (eq. 16).
  Scalar log_contact(Scalar force) const {
    const Scalar u = (force - mean) / stddev;
    return -Scalar(0.5) * u * u - std::log(stddev) - Scalar(0.91893853320467274178);  // log sqrt(2 pi)
  }

  // P(C | F) (eq. 18), in the log domain so that neither density underflows to 0/0.
  Scalar contact_probability(Scalar abs_force) const {
    const Scalar force = std::fabs(abs_force);
    if (phi <= Scalar(0)) return Scalar(0);
    if (phi >= Scalar(1)) return Scalar(1);
    const Scalar log_c = std::log(phi) + log_contact(force);
    const Scalar log_nc = std::log(Scalar(1) - phi) + log_no_contact(force);
    const Scalar diff = log_nc - log_c;  // P(C|F) = 1 / (1 + exp(diff))
    if (diff > Scalar(80)) return std::exp(-diff);
    return Scalar(1) / (Scalar(1) + std::exp(diff));
  }
};

}  // namespace incontact
