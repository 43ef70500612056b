#include "server/web_report_server.h"

#include <httplib.h>

#include <filesystem>

#include "absl/strings/str_cat.h"
#include "server/server_log.h"

namespace dynderiv::server {
namespace {

using Params = std::multimap<std::string, std::string>;

void Send(httplib::Response& res, const WebReply& reply) {
  res.status = reply.status;
  res.set_content(ReplyText(reply), "application/json");
}

}  // namespace

absl::StatusOr<std::unique_ptr<WebReportServer>> WebReportServer::Start(
    const WebReportOptions& options, WebApi& api,
    const TokenAuthenticator& auth) {
  std::unique_ptr<WebReportServer> s(new WebReportServer());
  s->http_ = std::make_unique<httplib::Server>();
  httplib::Server& http = *s->http_;
  if (!std::filesystem::is_directory(options.web_root) ||
      !http.set_mount_point("/", options.web_root)) {
    return absl::NotFoundError(
        absl::StrCat("web_root ", options.web_root,
                     " is not a directory of the web report"));
  }
  if (!options.reference_dir.empty() &&
      std::filesystem::is_directory(options.reference_dir)) {
    http.set_mount_point("/reference", options.reference_dir);
  }
  const std::string chart_js = options.chart_js;
  http.Get("/vendor/chart.js", [chart_js](const httplib::Request&,
                                          httplib::Response& res) {
    std::ifstream in(chart_js, std::ios::binary);
    if (!in) {
      Send(res, {404,
                 {{"error", "Chart.js is not installed at " + chart_js +
                                " (apt install libjs-chart.js)"}}});
      return;
    }
    std::string body((std::istreambuf_iterator<char>(in)), {});
    res.set_content(body, "text/javascript");
  });
  // Authorization first: every /api/ route below sees an allowed caller.
  http.set_pre_routing_handler(
      [&auth](const httplib::Request& req, httplib::Response& res) {
        if (req.path.rfind("/api/", 0) != 0) {
          return httplib::Server::HandlerResponse::Unhandled;
        }
        if (req.method != "GET" && req.method != "HEAD") {
          res.set_header("Allow", "GET");
          Send(res, {405, {{"error", "the web API is read-only (GET)"}}});
          return httplib::Server::HandlerResponse::Handled;
        }
        auto who = auth.Authorize(req.get_header_value("Authorization"),
                                  Role::kRead, absl::StrCat("GET ", req.path));
        if (!who.ok()) {
          if (absl::IsUnauthenticated(who.status())) {
            res.set_header("WWW-Authenticate", "Bearer");
          }
          Send(res, ErrorReply(who.status()));
          return httplib::Server::HandlerResponse::Handled;
        }
        return httplib::Server::HandlerResponse::Unhandled;
      });
  http.Get("/api/cases",
           [&api](const httplib::Request& req, httplib::Response& res) {
             Send(res, api.Cases(req.params));
           });
  http.Get(R"(/api/cases/([^/]+))",
           [&api](const httplib::Request& req, httplib::Response& res) {
             Send(res, api.Case(req.matches[1]));
           });
  http.Get(R"(/api/cases/([^/]+)/history)",
           [&api](const httplib::Request& req, httplib::Response& res) {
             Send(res, api.History(req.matches[1], req.params));
           });
  http.Get(R"(/api/cases/([^/]+)/residuals)",
           [&api](const httplib::Request& req, httplib::Response& res) {
             Send(res, api.Residuals(req.matches[1]));
           });
  http.Get(R"(/api/cases/([^/]+)/derivatives)",
           [&api](const httplib::Request& req, httplib::Response& res) {
             Send(res, api.Derivatives(req.matches[1], req.params));
           });
  http.Get("/api/derivatives",
           [&api](const httplib::Request& req, httplib::Response& res) {
             Send(res, api.Query(req.params));
           });
  http.set_error_handler([](const httplib::Request& req,
                            httplib::Response& res) {
    if (req.path.rfind("/api/", 0) == 0 && res.body.empty()) {
      Send(res,
           {res.status, {{"error", absl::StrCat("no endpoint ", req.path)}}});
    }
  });
  http.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr) {
        Send(res, {500, {{"error", "internal error"}}});
      });
  http.Post(".*", [](const httplib::Request&, httplib::Response& res) {
    res.set_header("Allow", "GET");
    Send(res, {405, {{"error", "the web report is read-only (GET)"}}});
  });

  const auto colon = options.address.rfind(':');
  if (colon == std::string::npos) {
    return absl::InvalidArgumentError(
        absl::StrCat("http = \"", options.address, "\" is not host:port"));
  }
  const std::string host = options.address.substr(0, colon);
  const int requested = std::atoi(options.address.c_str() + colon + 1);
  const int port = requested == 0
                       ? http.bind_to_any_port(host)
                       : (http.bind_to_port(host, requested) ? requested : -1);
  if (port <= 0) {
    return absl::UnavailableError(
        absl::StrCat("cannot listen for HTTP on ", options.address));
  }
  s->address_ = absl::StrCat(host, ":", port);
  s->thread_ = std::thread([&http] { http.listen_after_bind(); });
  return s;
}

void WebReportServer::Stop() {
  if (http_) http_->stop();
  if (thread_.joinable()) thread_.join();
}

WebReportServer::~WebReportServer() { Stop(); }

}  // namespace dynderiv::server
