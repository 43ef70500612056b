#include "solver/run/base_part.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "solver/ident/forced_identification.h"
#include "solver/run/history_channels.h"

namespace dynderiv::run {

absl::StatusOr<ident::IdentificationResult> IdentifyBasePart(
    const ident::TimeHistory& history, const ident::ForcedOptions& options) {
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
      ident::TimeHistory(history.time(), std::move(channels)), options);
}

}  // namespace dynderiv::run
