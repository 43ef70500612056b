#include "server/history_store.h"

#include <algorithm>
#include <cstring>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "server/case_id.h"
#include "solver/status/field_violation.h"
#include "solver/status/status_macros.h"

namespace dynderiv::server {
namespace {

absl::StatusOr<std::vector<std::string>> ChannelsOf(Database& db,
                                                    int64_t case_id) {
  ASSIGN_OR_RETURN(auto stmt,
                   db.Prepare("SELECT channels FROM cases WHERE id = ?"));
  stmt->Bind(1, case_id);
  ASSIGN_OR_RETURN(auto row, stmt->Step());
  if (!row) {
    return absl::NotFoundError(
        absl::StrCat("case ", FormatCaseId(case_id), " does not exist"));
  }
  const std::string text = stmt->Text(0);
  if (text.empty()) return std::vector<std::string>();
  return std::vector<std::string>(absl::StrSplit(text, ','));
}

std::vector<std::string> NamesOf(const run::StepSample& s) {
  std::vector<std::string> names;
  for (const auto& [name, value] : s.channels) names.push_back(name);
  return names;
}

}  // namespace

absl::Status HistoryStore::Append(int64_t case_id,
                                  const std::vector<run::StepSample>& samples) {
  if (samples.empty()) return absl::OkStatus();
  return pool_.Write([&](Database& db) -> absl::Status {
    ASSIGN_OR_RETURN(auto channels, ChannelsOf(db, case_id));
    const std::vector<std::string> names = NamesOf(samples.front());
    if (channels.empty()) {
      ASSIGN_OR_RETURN(
          auto set, db.Prepare("UPDATE cases SET channels = ? WHERE id = ?"));
      set->Bind(1, absl::StrJoin(names, ",")).Bind(2, case_id);
      RETURN_IF_ERROR(set->Run());
    } else if (channels != names) {
      return absl::InternalError(absl::StrCat(
          "case ", FormatCaseId(case_id), ": samples with channels ",
          absl::StrJoin(names, ","), " after ", absl::StrJoin(channels, ",")));
    }
    std::vector<double> packed;
    for (const run::StepSample& sample : samples) {
      packed.clear();
      for (const auto& [name, value] : sample.channels) packed.push_back(value);
      auto insert = db.Prepare(
          "INSERT INTO samples (case_id, step, t, data) VALUES (?, ?, ?, ?)");
      if (!insert.ok()) return insert.status();
      (*insert)
          ->Bind(1, case_id)
          .Bind(2, int64_t{sample.step})
          .Bind(3, sample.t)
          .BindBlob(4, packed.data(), packed.size() * sizeof(double));
      if (auto s = (*insert)->Run(); !s.ok()) {
        return absl::Status(
            s.code(), absl::StrCat("case ", FormatCaseId(case_id), " step ",
                                   sample.step, ": ", s.message()));
      }
    }
    return absl::OkStatus();
  });
}

absl::Status HistoryStore::Truncate(int64_t case_id, int64_t last_step) {
  return pool_.Write([&](Database& db) -> absl::Status {
    auto samples =
        db.Prepare("DELETE FROM samples WHERE case_id = ? AND step > ?");
    if (!samples.ok()) return samples.status();
    (*samples)->Bind(1, case_id).Bind(2, last_step);
    RETURN_IF_ERROR((*samples)->Run());
    if (last_step >= 0) return absl::OkStatus();
    // No sample left: the next run may carry other channels.
    ASSIGN_OR_RETURN(auto channels,
                     db.Prepare("UPDATE cases SET channels = '' WHERE id = ?"));
    channels->Bind(1, case_id);
    return channels->Run();
  });
}

absl::StatusOr<std::pair<int64_t, int64_t>> HistoryStore::Extent(
    int64_t case_id) {
  std::pair<int64_t, int64_t> extent{0, -1};
  absl::Status s = pool_.Read([&](Database& db) -> absl::Status {
    auto stmt = db.Prepare(
        "SELECT COUNT(*), COALESCE(MAX(step), -1) FROM samples WHERE case_id "
        "= ?");
    if (!stmt.ok()) return stmt.status();
    (*stmt)->Bind(1, case_id);
    RETURN_IF_ERROR((*stmt)->Step().status());
    extent = {(*stmt)->Int(0), (*stmt)->Int(1)};
    return absl::OkStatus();
  });
  if (!s.ok()) return s;
  return extent;
}

absl::Status HistoryStore::ClearResiduals(int64_t case_id) {
  return TruncateResiduals(case_id, -1);
}

absl::Status HistoryStore::TruncateResiduals(int64_t case_id,
                                             int64_t last_iteration) {
  return pool_.Write([&](Database& db) -> absl::Status {
    ASSIGN_OR_RETURN(
        auto residuals,
        db.Prepare(
            "DELETE FROM residuals WHERE case_id = ? AND iteration > ?"));
    residuals->Bind(1, case_id).Bind(2, last_iteration);
    return residuals->Run();
  });
}

absl::Status HistoryStore::AppendResiduals(
    int64_t case_id, const std::vector<std::pair<int, double>>& residuals) {
  if (residuals.empty()) return absl::OkStatus();
  return pool_.Write([&](Database& db) -> absl::Status {
    for (const auto& [iteration, residual] : residuals) {
      auto insert = db.Prepare(
          "INSERT INTO residuals (case_id, iteration, residual) VALUES (?, ?, "
          "?)");
      if (!insert.ok()) return insert.status();
      (*insert)->Bind(1, case_id).Bind(2, int64_t{iteration}).Bind(3, residual);
      RETURN_IF_ERROR((*insert)->Run());
    }
    return absl::OkStatus();
  });
}

absl::StatusOr<std::vector<std::pair<int, double>>> HistoryStore::Residuals(
    int64_t case_id) {
  std::vector<std::pair<int, double>> out;
  absl::Status s = pool_.Read([&](Database& db) -> absl::Status {
    auto stmt = db.Prepare(
        "SELECT iteration, residual FROM residuals WHERE case_id = ? ORDER BY "
        "iteration");
    if (!stmt.ok()) return stmt.status();
    (*stmt)->Bind(1, case_id);
    for (;;) {
      ASSIGN_OR_RETURN(auto row, (*stmt)->Step());
      if (!row) break;
      out.emplace_back(static_cast<int>((*stmt)->Int(0)), (*stmt)->Double(1));
    }
    return absl::OkStatus();
  });
  if (!s.ok()) return s;
  return out;
}

absl::StatusOr<HistorySlice> HistoryStore::Read(
    int64_t case_id, const std::vector<std::string>& channels,
    uint64_t from_step, uint32_t stride, uint32_t limit) {
  HistorySlice slice;
  absl::Status s = pool_.Read([&](Database& db) -> absl::Status {
    ASSIGN_OR_RETURN(auto stored, ChannelsOf(db, case_id));
    // -1 selects the t column, otherwise the index in the packed row.
    std::vector<int> source;
    const std::vector<std::string> wanted = [&] {
      if (!channels.empty()) return channels;
      std::vector<std::string> all = {"t"};
      all.insert(all.end(), stored.begin(), stored.end());
      return all;
    }();
    for (const std::string& name : wanted) {
      if (name == "t") {
        source.push_back(-1);
        continue;
      }
      auto it = std::find(stored.begin(), stored.end(), name);
      if (it == stored.end()) {
        return InvalidField(
            "channels", absl::StrCat("\"", name.substr(0, 64), "\""),
            absl::StrCat("a channel of case ", FormatCaseId(case_id),
                         " (known: t", stored.empty() ? "" : ", ",
                         absl::StrJoin(stored, ", "), ")"));
      }
      source.push_back(static_cast<int>(it - stored.begin()));
    }
    slice.channels = wanted;
    slice.columns.resize(wanted.size());
    auto stmt = db.Prepare(
        "SELECT step, t, data FROM samples WHERE case_id = ? AND step >= ? "
        "AND (step - ?) % ? = 0 ORDER BY step LIMIT ?");
    if (!stmt.ok()) return stmt.status();
    (*stmt)
        ->Bind(1, case_id)
        .Bind(2, static_cast<int64_t>(from_step))
        .Bind(3, static_cast<int64_t>(from_step))
        .Bind(4, int64_t{stride})
        .Bind(5, int64_t{limit} + 1);
    for (;;) {
      ASSIGN_OR_RETURN(auto row, (*stmt)->Step());
      if (!row) break;
      const int64_t step = (*stmt)->Int(0);
      if (slice.steps.size() == limit) {
        slice.next_step = step;
        break;
      }
      const std::string data = (*stmt)->Blob(2);
      if (data.size() != stored.size() * sizeof(double)) {
        return absl::DataLossError(
            absl::StrCat("case ", FormatCaseId(case_id), " step ", step,
                         ": stored sample has the wrong size"));
      }
      slice.steps.push_back(static_cast<uint64_t>(step));
      for (size_t c = 0; c < source.size(); ++c) {
        double v = (*stmt)->Double(1);
        if (source[c] >= 0) {
          std::memcpy(&v, data.data() + source[c] * sizeof(double),
                      sizeof(double));
        }
        slice.columns[c].push_back(v);
      }
    }
    return absl::OkStatus();
  });
  if (!s.ok()) return s;
  return slice;
}

}  // namespace dynderiv::server
