#include "server/history_server.hpp"

#include <chrono>

#include "fleet_api/api_reply.hpp"
#include "fleet_api/history_page.hpp"
#include "server/request_authorization.hpp"

namespace lf::server {
namespace {

using nlohmann::ordered_json;

constexpr const char* kProgram = "lf-history-server";

// The span of what is recorded, so that a page opened on an old history shows its time rather
// than the empty last hour.
ordered_json span_json(storage::HistoryReader& history) {
  const storage::HistorySpan span = history.span();
  return {{"read_only", true},
          {"first_ms", span.first_ms ? ordered_json(*span.first_ms) : ordered_json()},
          {"last_ms", span.last_ms ? ordered_json(*span.last_ms) : ordered_json()}};
}

std::string type_of(const api::ParsedRequest& request) {
  return std::visit([](const auto& r) { return std::string(r.kType); }, request.request);
}

}  // namespace

HistoryServer::HistoryServer(HistoryServerOptions options)
    : options_(std::move(options)),
      access_(options_.access ? *options_.access : api::AccessControl::open_access()),
      token_attempts_(options_.token_attempts),
      history_(options_.database, std::chrono::milliseconds(5000),
               storage::HistoryReader::Mode::alone) {
  const auto handler = [this](const api::ParsedRequest& request, ClientConnection& connection) {
    return handle(request, connection);
  };
  if (options_.http)
    http_ = std::make_unique<HttpListener>(io_, *options_.http, handler, connections_);
  if (options_.listen)
    tcp_ = std::make_unique<ApiListener>(io_, options_.listen->first, options_.listen->second,
                                         handler, connections_);
}

HistoryServer::~HistoryServer() {
  stop();
}

std::optional<unsigned short> HistoryServer::http_port() const {
  return http_ ? std::optional<unsigned short>(http_->port()) : std::nullopt;
}

std::optional<unsigned short> HistoryServer::tcp_port() const {
  return tcp_ ? std::optional<unsigned short>(tcp_->port()) : std::nullopt;
}

void HistoryServer::run() {
  auto guard = boost::asio::make_work_guard(io_);
  io_.run();
}

void HistoryServer::stop() {
  if (http_) http_->stop();
  if (tcp_) tcp_->stop();
  connections_.close_all();
  io_.stop();
}

std::string HistoryServer::handle(const api::ParsedRequest& request, ClientConnection& connection) {
  const auto authorized = authorize(access_, token_attempts_, request, connection, kProgram);
  if (const auto* error = std::get_if<api::ApiError>(&authorized)) return api::error_reply(*error);
  const auto& authorization = std::get<api::Authorization>(authorized);
  std::variant<ordered_json, api::ApiError> reply;
  if (const auto* hello = std::get_if<api::HelloRequest>(&request.request)) {
    if (auto error = protocol_error(*hello)) {
      reply = *error;
    } else {
      ordered_json result = open_session(kProgram, request, authorization, connection);
      result["history"] = span_json(history_);
      reply = std::move(result);
    }
  } else if (const auto* history = std::get_if<api::GetHistoryRequest>(&request.request)) {
    reply = api::history_page(history_, *history);
  } else {
    const std::string type = type_of(request);
    reply = api::ApiError{api::ErrorCode::conflict,
                          type + ": " + kProgram +
                              " serves a recorded history, read-only: it answers hello and "
                              "get_history only",
                          std::nullopt, "type"};
  }
  if (auto* error = std::get_if<api::ApiError>(&reply)) {
    error->id = request.id;
    return api::error_reply(*error);
  }
  return api::ok_reply(request.id, std::get<ordered_json>(reply));
}

}  // namespace lf::server
