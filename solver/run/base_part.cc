#include "solver/run/base_part.h"

#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "solver/ident/forced_identification.h"
#include "solver/run/history_channels.h"

namespace dynderiv::run {

absl::StatusOr<ident::IdentificationResult> IdentifyBasePart(
    const ident::TimeHistory& history, const ident::ForcedOptions& options,
    const ident::IdentificationResult& total) {
  // The cycles before the total's window are the transient to discard.
  ident::ForcedOptions same_window = options;
  const double period =
      (total.window_end - total.window_start) / total.cycles_used;
  same_window.transient_cycles = int(std::floor(
      (total.window_start - history.time().front()) / period + 1e-6));
  std::map<std::string, std::vector<double>> channels;
  for (const std::string& name : history.ChannelNames()) {
    if (name != channel::kCN && name != channel::kCm) {
      channels[name] = history.Channel(name);
    }
  }
  channels[channel::kCm] = history.Channel(channel::kCmBase);
  const std::vector<double>& cn = history.Channel(channel::kCNBase);
  if (ident::RequireVarying(cn, channel::kCNBase).ok()) {
    channels[channel::kCN] = cn;
  }
  return ident::IdentifyForced(
      ident::TimeHistory(history.time(), std::move(channels)), same_window);
}

}  // namespace dynderiv::run
