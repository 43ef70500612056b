#include "solver/ident/history_csv.h"

#include <cmath>
#include <fstream>
#include <map>
#include <vector>

#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "absl/strings/string_view.h"

namespace dynderiv::ident {
namespace {

std::vector<std::string> SplitRow(absl::string_view line) {
  std::vector<std::string> cells = absl::StrSplit(line, ',');
  for (auto& cell : cells) {
    cell = std::string(absl::StripAsciiWhitespace(cell));
  }
  return cells;
}

bool IsSkippable(absl::string_view line) {
  const absl::string_view stripped = absl::StripAsciiWhitespace(line);
  return stripped.empty() || stripped.front() == '#';
}

}  // namespace

absl::StatusOr<TimeHistory> ReadHistoryCsv(std::istream& in,
                                           absl::string_view source_name) {
  std::string line;
  int line_number = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++line_number;
    if (IsSkippable(line)) continue;
    header = SplitRow(line);
    break;
  }
  if (header.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat(source_name, ": no header line naming the columns"));
  }
  int time_column = -1;
  std::map<std::string, int> seen;
  for (int c = 0; c < static_cast<int>(header.size()); ++c) {
    if (header[c].empty()) {
      return absl::InvalidArgumentError(absl::StrCat(
          source_name, ":", line_number, ": column ", c + 1, " has no name"));
    }
    if (!seen.emplace(header[c], c).second) {
      return absl::InvalidArgumentError(
          absl::StrCat(source_name, ":", line_number, ": column '", header[c],
                       "' appears twice"));
    }
    if (header[c] == kTime) time_column = c;
  }
  if (time_column < 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        source_name, ": header has no column 't' (nondimensional time)"));
  }

  std::vector<std::vector<double>> columns(header.size());
  while (std::getline(in, line)) {
    ++line_number;
    if (IsSkippable(line)) continue;
    const std::vector<std::string> cells = SplitRow(line);
    if (cells.size() != header.size()) {
      return absl::InvalidArgumentError(absl::StrCat(
          source_name, ":", line_number, ": ", cells.size(),
          " fields but the header names ", header.size(), " columns"));
    }
    for (size_t c = 0; c < cells.size(); ++c) {
      double value = 0.0;
      if (!absl::SimpleAtod(cells[c], &value) || !std::isfinite(value)) {
        return absl::InvalidArgumentError(
            absl::StrCat(source_name, ":", line_number, ": column '", header[c],
                         "': '", cells[c], "' is not a finite number"));
      }
      columns[c].push_back(value);
    }
    const std::vector<double>& t = columns[time_column];
    if (t.size() > 1 && t.back() <= t[t.size() - 2]) {
      return absl::InvalidArgumentError(
          absl::StrCat(source_name, ":", line_number,
                       ": column 't' must increase "
                       "strictly, but t=",
                       t.back(), " follows t=", t[t.size() - 2]));
    }
  }
  if (columns[time_column].empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat(source_name, ": no data rows after the header"));
  }

  std::map<std::string, std::vector<double>> channels;
  for (size_t c = 0; c < header.size(); ++c) {
    if (static_cast<int>(c) == time_column) continue;
    channels.emplace(header[c], std::move(columns[c]));
  }
  return TimeHistory(std::move(columns[time_column]), std::move(channels));
}

absl::Status WriteHistoryCsv(const TimeHistory& history,
                             const std::vector<std::string>& comments,
                             std::ostream& out) {
  for (const std::string& comment : comments) out << "# " << comment << "\n";
  const std::vector<std::string> names = history.ChannelNames();
  out << kTime;
  for (const std::string& name : names) out << "," << name;
  out << "\n";
  for (size_t i = 0; i < history.size(); ++i) {
    out << absl::StrFormat("%.17g", history.time()[i]);
    for (const std::string& name : names) {
      out << absl::StrFormat(",%.17g", history.Channel(name)[i]);
    }
    out << "\n";
  }
  if (!out) return absl::DataLossError("writing the history failed");
  return absl::OkStatus();
}

absl::StatusOr<TimeHistory> ReadHistoryCsvFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    return absl::NotFoundError(
        absl::StrCat("cannot open history file '", path, "'"));
  }
  return ReadHistoryCsv(in, path);
}

}  // namespace dynderiv::ident
