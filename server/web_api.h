#ifndef DYNDERIV_SERVER_WEB_API_H_
#define DYNDERIV_SERVER_WEB_API_H_

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "server/case_store.h"
#include "server/derivative_store.h"
#include "server/history_store.h"

namespace dynderiv::server {

// One JSON answer of the web report's read-only API: an HTTP status and
// the body ({"error": "..."} for anything but 200).
struct WebReply {
  int status = 200;
  nlohmann::json body;
};

// The web report's JSON API over the store (the same data and checks as
// the gRPC service; messages in the proto JSON mapping with the proto's
// field names). `query` holds the URL's parameters.
class WebApi {
 public:
  WebApi(CaseStore& cases, HistoryStore& history, DerivativeStore& derivatives)
      : cases_(cases), history_(history), derivatives_(derivatives) {}

  // /api/cases?state=&tag=&name=&page_size=&page_token=
  WebReply Cases(const std::multimap<std::string, std::string>& query);
  // /api/cases/{id}
  WebReply Case(const std::string& id);
  // /api/cases/{id}/history?channels=a,b&stride=N&from_step=S
  WebReply History(const std::string& id,
                   const std::multimap<std::string, std::string>& query);
  // /api/cases/{id}/residuals: the steady (pseudo-time) convergence of the
  // case's steady solves — the initial flow of an unsteady case, both of a
  // rotary pair — as {"iterations": [...], "residuals": [...]}, numbered on
  // across the solves, at most 200000 rows.
  WebReply Residuals(const std::string& id);
  // /api/cases/{id}/derivatives?normalization=L_OVER_2V
  WebReply Derivatives(const std::string& id,
                       const std::multimap<std::string, std::string>& query);
  // /api/derivatives?family=&mach_min=&mach_max=&...&name=&method=
  //   &param.<path>_min=&param.<path>_max=&normalization=&page_size=
  WebReply Query(const std::multimap<std::string, std::string>& query);

 private:
  CaseStore& cases_;
  HistoryStore& history_;
  DerivativeStore& derivatives_;
};

// 200 for OK, else the HTTP status of `status`'s code with its message.
WebReply ErrorReply(const absl::Status& status);

// The reply's body as sent. Bytes that are not UTF-8 (a message quoting a
// bad parameter) become U+FFFD instead of failing the reply.
std::string ReplyText(const WebReply& reply);

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_WEB_API_H_
