// The web report's JSON API (server/web_api.h) as a browser reaches it:
// the first byte picks the endpoint, the rest is "ID?QUERY" or "?QUERY",
// parsed by cpp-httplib's own query parser as the server does, over a
// store of its own. Invariants: the status is one the API documents, an
// error body carries an error text, and every body serializes (a message
// echoing bytes that are not UTF-8 must not throw in the reply).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <set>
#include <string>

#include "server/case_store.h"
#include "server/connection_pool.h"
#include "server/derivative_store.h"
#include "server/history_store.h"
#include "server/web_api.h"
#include "tests/fuzz/fuzz_check.h"

// Last: httplib.h pulls in <resolv.h>, whose `_res` macro breaks Eigen's
// headers included above.
#include <httplib.h>

namespace {

using dynderiv::server::WebApi;
using dynderiv::server::WebReply;

struct Store {
  std::unique_ptr<dynderiv::server::ConnectionPool> pool;
  std::unique_ptr<dynderiv::server::CaseStore> cases;
  std::unique_ptr<dynderiv::server::HistoryStore> history;
  std::unique_ptr<dynderiv::server::DerivativeStore> derivatives;
  std::unique_ptr<WebApi> api;
};

WebApi& Api() {
  static Store* store = [] {
    const std::string path =
        (std::filesystem::temp_directory_path() /
         ("web_query_fuzz." + std::to_string(::getpid()) + ".db"))
            .string();
    for (const char* suffix : {"", "-wal", "-shm"}) {
      std::filesystem::remove(path + suffix);
    }
    auto* s = new Store;
    auto pool = dynderiv::server::ConnectionPool::Open(path);
    FUZZ_CHECK(pool.ok(), "cannot open the store");
    s->pool = std::move(*pool);
    s->cases = std::make_unique<dynderiv::server::CaseStore>(*s->pool);
    s->history = std::make_unique<dynderiv::server::HistoryStore>(*s->pool);
    s->derivatives =
        std::make_unique<dynderiv::server::DerivativeStore>(*s->pool);
    s->api = std::make_unique<WebApi>(*s->cases, *s->history, *s->derivatives);
    return s;
  }();
  return *store->api;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1 || size > 8192) return 0;
  const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  const size_t mark = rest.find('?');
  const std::string id = rest.substr(0, mark);
  httplib::Params params;
  if (mark != std::string::npos) {
    httplib::detail::parse_query_text(rest.substr(mark + 1), params);
  }
  WebApi& api = Api();
  WebReply reply;
  switch (data[0] % 6) {
    case 0:
      reply = api.Cases(params);
      break;
    case 1:
      reply = api.Case(id);
      break;
    case 2:
      reply = api.History(id, params);
      break;
    case 3:
      reply = api.Residuals(id);
      break;
    case 4:
      reply = api.Derivatives(id, params);
      break;
    default:
      reply = api.Query(params);
      break;
  }
  static const std::set<int> kStatuses = {200, 400, 401, 403, 404, 429, 503};
  FUZZ_CHECK(kStatuses.count(reply.status) == 1,
             std::to_string(reply.status).c_str());
  if (reply.status != 200) {
    FUZZ_CHECK(reply.body.contains("error") &&
                   reply.body["error"].is_string() &&
                   !reply.body["error"].get<std::string>().empty(),
               "an error reply with no error text");
  }
  try {
    (void)dynderiv::server::ReplyText(reply);
  } catch (const std::exception& e) {
    FUZZ_CHECK(false, e.what());
  }
  return 0;
}
