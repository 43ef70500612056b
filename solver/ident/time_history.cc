#include "solver/ident/time_history.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/string_view.h"

namespace dynderiv::ident {

std::vector<std::string> TimeHistory::ChannelNames() const {
  std::vector<std::string> names;
  names.reserve(channels_.size());
  for (const auto& [name, values] : channels_) names.push_back(name);
  return names;
}

void TimeHistory::Append(double t, const std::map<std::string, double>& row) {
  time_.push_back(t);
  for (const auto& [name, value] : row) channels_[name].push_back(value);
}

absl::Status TimeHistory::Validate(size_t min_samples) const {
  if (time_.size() < min_samples) {
    return absl::InvalidArgumentError(absl::StrCat("history has ", time_.size(),
                                                   " samples; at least ",
                                                   min_samples, " are needed"));
  }
  for (size_t i = 0; i < time_.size(); ++i) {
    if (!std::isfinite(time_[i])) {
      return absl::InvalidArgumentError(absl::StrCat(
          "column 't' sample ", i, " is ", time_[i], ", not a finite number"));
    }
    if (i > 0 && time_[i] <= time_[i - 1]) {
      return absl::InvalidArgumentError(
          absl::StrCat("column 't' must increase strictly: sample ", i,
                       " has t=", time_[i], " after t=", time_[i - 1]));
    }
  }
  for (const auto& [name, values] : channels_) {
    if (values.size() != time_.size()) {
      return absl::InvalidArgumentError(
          absl::StrCat("column '", name, "' has ", values.size(),
                       " samples but 't' has ", time_.size()));
    }
    for (size_t i = 0; i < values.size(); ++i) {
      if (!std::isfinite(values[i])) {
        return absl::InvalidArgumentError(
            absl::StrCat("column '", name, "' sample ", i, " is ", values[i],
                         ", not a finite number"));
      }
    }
  }
  return absl::OkStatus();
}

absl::Status RequireVarying(const std::vector<double>& values,
                            absl::string_view name) {
  if (values.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat("column '", name, "' is empty"));
  }
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  if (*hi - *lo <= 1e-12 * std::max(1.0, std::abs(*hi))) {
    return absl::InvalidArgumentError(
        absl::StrCat("column '", name, "' is constant (", *lo,
                     " at every sample): there is no response to identify"));
  }
  return absl::OkStatus();
}

}  // namespace dynderiv::ident
