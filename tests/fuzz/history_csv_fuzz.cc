// A time-history CSV (`dynderiv identify --history`) through
// ReadHistoryCsv. Invariant: a history that reads is written and read back
// exactly (WriteHistoryCsv promises a lossless round trip).
#include <bit>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "solver/ident/history_csv.h"
#include "tests/fuzz/fuzz_check.h"

namespace {

// Bit for bit, so that a NaN read back as NaN counts as the same.
bool Same(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::bit_cast<uint64_t>(a[i]) != std::bit_cast<uint64_t>(b[i])) {
      return false;
    }
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace dynderiv;
  if (size > 1 << 20) return 0;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  absl::StatusOr<ident::TimeHistory> history =
      ident::ReadHistoryCsv(in, "fuzz");
  if (!history.ok()) return 0;
  std::ostringstream out;
  FUZZ_CHECK(ident::WriteHistoryCsv(*history, {}, out).ok(),
             "a history that was read does not write");
  std::istringstream back_in(out.str());
  absl::StatusOr<ident::TimeHistory> back =
      ident::ReadHistoryCsv(back_in, "round trip");
  FUZZ_CHECK(back.ok(), out.str().c_str());
  FUZZ_CHECK(Same(back->time(), history->time()),
             "t changed in the round trip");
  FUZZ_CHECK(back->ChannelNames() == history->ChannelNames(),
             "the channels changed in the round trip");
  for (const std::string& name : history->ChannelNames()) {
    FUZZ_CHECK(Same(back->Channel(name), history->Channel(name)), name.c_str());
  }
  return 0;
}
