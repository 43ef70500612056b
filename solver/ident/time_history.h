#ifndef DYNDERIV_SOLVER_IDENT_TIME_HISTORY_H_
#define DYNDERIV_SOLVER_IDENT_TIME_HISTORY_H_

#include <map>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace dynderiv::ident {

// Channel names shared by the CSV reader, the runner's samples and the API.
inline constexpr absl::string_view kTime = "t";              // t* = t·V∞/L
inline constexpr absl::string_view kAlphaDeg = "alpha_deg";  // degrees
inline constexpr absl::string_view kThetaDeg = "theta_deg";  // degrees
inline constexpr absl::string_view kPitchRate = "q";         // q·L/V∞
inline constexpr absl::string_view kNormalForce = "CN";
inline constexpr absl::string_view kAxialForce = "CA";
inline constexpr absl::string_view kPitchMoment = "Cm";

// Sampled time history: a strictly increasing nondimensional time and any
// number of named channels of the same length.
class TimeHistory {
 public:
  TimeHistory() = default;

  // REQUIRES: every channel has time.size() samples (checked by Validate).
  TimeHistory(std::vector<double> time,
              std::map<std::string, std::vector<double>> channels)
      : time_(std::move(time)), channels_(std::move(channels)) {}

  const std::vector<double>& time() const { return time_; }
  size_t size() const { return time_.size(); }

  bool Has(absl::string_view name) const {
    return channels_.find(std::string(name)) != channels_.end();
  }
  // REQUIRES: Has(name).
  const std::vector<double>& Channel(absl::string_view name) const {
    return channels_.at(std::string(name));
  }
  void SetChannel(std::string name, std::vector<double> values) {
    channels_[std::move(name)] = std::move(values);
  }
  // Adds one sample in place (amortized O(channels)): `t` and a value for
  // each named channel. The first row creates the channels.
  // REQUIRES: every row names the same channels (checked by Validate).
  void Append(double t, const std::map<std::string, double>& row);
  std::vector<std::string> ChannelNames() const;

  // Checks what every identification relies on: at least `min_samples`
  // samples, strictly increasing finite time, finite channel values of the
  // right length. Messages name the column, the row and the value.
  absl::Status Validate(size_t min_samples) const;

 private:
  std::vector<double> time_;
  std::map<std::string, std::vector<double>> channels_;
};

// Fails when the channel does not vary (max - min <= 1e-12·max(1, |max|)),
// which leaves nothing to identify.
absl::Status RequireVarying(const std::vector<double>& values,
                            absl::string_view name);

}  // namespace dynderiv::ident

#endif  // DYNDERIV_SOLVER_IDENT_TIME_HISTORY_H_
