#ifndef DYNDERIV_SERVER_WEB_REPORT_SERVER_H_
#define DYNDERIV_SERVER_WEB_REPORT_SERVER_H_

#include <memory>
#include <string>
#include <thread>

#include "absl/status/statusor.h"
#include "server/token_auth.h"
#include "server/web_api.h"

namespace httplib {
class Server;
}

namespace dynderiv::server {

struct WebReportOptions {
  std::string address;   // host:port (port 0 picks one)
  std::string web_root;  // web-report/: index.html, case.html, ...
  std::string
      chart_js;  // Debian's libjs-chart.js build, served as /vendor/chart.js
  std::string reference_dir;  // cases/reference: JSON reference points
};

// The web report over HTTP (cpp-httplib): the static pages, Chart.js, the
// reference point files, and the read-only JSON API of web_api.h. With
// tokens configured every /api/ call needs "Authorization: Bearer <token>"
// (any role may read); the static files carry no data and need none.
// Nothing is written through HTTP: other methods get 405.
class WebReportServer {
 public:
  static absl::StatusOr<std::unique_ptr<WebReportServer>> Start(
      const WebReportOptions& options, WebApi& api,
      const TokenAuthenticator& auth);
  ~WebReportServer();

  const std::string& address() const { return address_; }
  void Stop();

 private:
  WebReportServer() = default;
  std::unique_ptr<httplib::Server> http_;
  std::thread thread_;
  std::string address_;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_WEB_REPORT_SERVER_H_
