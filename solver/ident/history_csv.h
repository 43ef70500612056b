#ifndef DYNDERIV_SOLVER_IDENT_HISTORY_CSV_H_
#define DYNDERIV_SOLVER_IDENT_HISTORY_CSV_H_

#include <istream>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "solver/ident/time_history.h"

namespace dynderiv::ident {

// Reads a time history from comma-separated text: an optional run of '#'
// comment lines, a header naming the columns, then one row per sample. The
// time column must be named 't'; every other column is kept under its header
// name (callers pick the ones they know: alpha_deg, theta_deg, q, CN, CA, Cm).
// Blank lines and '#' lines are skipped anywhere. Errors name the source,
// line, column and offending text.
absl::StatusOr<TimeHistory> ReadHistoryCsv(std::istream& in,
                                           absl::string_view source_name);

absl::StatusOr<TimeHistory> ReadHistoryCsvFile(const std::string& path);

// Writes `history` in the format ReadHistoryCsv reads: optional '#' comment
// lines, the header (t first, then the channels in name order), and 17
// significant digits so that a round trip is exact.
absl::Status WriteHistoryCsv(const TimeHistory& history,
                             const std::vector<std::string>& comments,
                             std::ostream& out);

}  // namespace dynderiv::ident

#endif  // DYNDERIV_SOLVER_IDENT_HISTORY_CSV_H_
