#ifndef DYNDERIV_SERVER_DERIVATIVE_STORE_H_
#define DYNDERIV_SERVER_DERIVATIVE_STORE_H_

#include <cstdint>

#include "absl/status/statusor.h"
#include "dynderiv/v1/service.pb.h"
#include "server/connection_pool.h"

namespace dynderiv::server {

// Replaces the case's derivatives with `response`'s, each with its
// provenance (rate derivatives are stored per q·L/V∞ whatever the
// response's normalization), and keeps the response's frequency, cycles
// and warnings. For use inside a write transaction.
absl::Status WriteDerivatives(Database& db, int64_t case_id,
                              const v1::GetDerivativesResponse& response);

// The derivative database: one case's results and the search across cases.
class DerivativeStore {
 public:
  explicit DerivativeStore(ConnectionPool& pool) : pool_(pool) {}

  // The stored results (empty until the case succeeded), rate derivatives
  // in `normalization` (unspecified: per q·L/V∞). NOT_FOUND for no case.
  absl::StatusOr<v1::GetDerivativesResponse> Get(
      int64_t case_id, v1::Normalization normalization);

  // REQUIRES: the request was validated (ranges, page size 1..10000).
  absl::StatusOr<v1::QueryDerivativesResponse> Query(
      const v1::QueryDerivativesRequest& request, uint32_t page_size);

  // The case list's headline of each case that has one: Cm_q_plus_alphadot
  // (per q·Lref/V) by the case's first method. One query for the page.
  struct Headline {
    std::string method;
    double value = 0.0, std_error = 0.0;
  };
  absl::StatusOr<std::map<int64_t, Headline>> Headlines(
      const std::vector<int64_t>& case_ids);

 private:
  ConnectionPool& pool_;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_DERIVATIVE_STORE_H_
