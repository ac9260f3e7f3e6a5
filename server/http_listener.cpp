#include "server/http_listener.hpp"

#include <chrono>
#include <memory>

// clang-format off
#include "server/asio.hpp"
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
// clang-format on

#include "server/static_files.hpp"
#include "server/websocket_line_transport.hpp"

namespace lf::server {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using asio::ip::tcp;

constexpr auto kRequestTimeout = std::chrono::seconds(30);

// What every answer of the web view says about itself: no framing by other sites, scripts and
// connections from this server only, no guessing of content types.
void set_security_headers(http::response<http::string_body>& response) {
  response.set(http::field::server, "lf-server");
  response.set(http::field::cache_control, "no-cache");
  response.set("X-Content-Type-Options", "nosniff");
  response.set("Referrer-Policy", "no-referrer");
  response.set("Content-Security-Policy",
               "default-src 'self'; connect-src 'self'; img-src 'self' data:; "
               "frame-ancestors 'none'");
}

// One HTTP connection: requests for files, until one asks to become the API's WebSocket.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, std::filesystem::path web_root, RequestHandler handler,
              ConnectionRegistry& registry, ConnectionLimits limits)
      : stream_(std::move(socket)),
        web_root_(std::move(web_root)),
        handler_(std::move(handler)),
        registry_(registry),
        limits_(limits) {}

  void read() {
    parser_.emplace();
    parser_->header_limit(16 * 1024);
    parser_->body_limit(16 * 1024);
    stream_.expires_after(kRequestTimeout);
    http::async_read(stream_, buffer_, *parser_,
                     [self = shared_from_this()](beast::error_code error, std::size_t) {
                       if (!error) self->on_request(self->parser_->release());
                     });
  }

 private:
  void on_request(http::request<http::string_body> request) {
    if (websocket::is_upgrade(request)) return upgrade(std::move(request));
    const StaticResponse file =
        static_file(web_root_, std::string(request.method_string()), std::string(request.target()));
    auto response = std::make_shared<http::response<http::string_body>>(
        static_cast<http::status>(file.status), request.version());
    set_security_headers(*response);
    response->set(http::field::content_type, file.content_type);
    response->keep_alive(request.keep_alive());
    response->body() = file.body;
    response->prepare_payload();
    http::async_write(stream_, *response,
                      [self = shared_from_this(), response](beast::error_code error, std::size_t) {
                        if (error || !response->keep_alive()) {
                          beast::error_code ignored;
                          self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
                          return;
                        }
                        self->read();
                      });
  }

  void refuse(http::status status, const std::string& why, unsigned version) {
    auto response = std::make_shared<http::response<http::string_body>>(status, version);
    set_security_headers(*response);
    response->set(http::field::content_type, "text/plain; charset=utf-8");
    response->keep_alive(false);
    response->body() = why + "\n";
    response->prepare_payload();
    http::async_write(stream_, *response,
                      [self = shared_from_this(), response](beast::error_code, std::size_t) {
                        beast::error_code ignored;
                        self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
                      });
  }

  void upgrade(http::request<http::string_body> request) {
    if (request.target() != "/api")
      return refuse(http::status::not_found, "the API's WebSocket is /api", request.version());
    const auto origin = request[http::field::origin], host = request[http::field::host];
    if (!same_origin({origin.data(), origin.size()}, {host.data(), host.size()}))
      return refuse(http::status::forbidden, "a page of another origin may not use the API",
                    request.version());
    if (at_client_limit(registry_, limits_))
      return refuse(http::status::service_unavailable, client_limit_message(limits_),
                    request.version());
    auto socket = std::make_shared<WebSocketStream>(std::move(stream_));
    socket->set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    socket->async_accept(request, [socket, handler = handler_, &registry = registry_,
                                   limits = limits_](beast::error_code error) {
      if (error) return;
      auto connection = std::make_shared<ClientConnection>(
          std::make_unique<WebSocketLineTransport>(std::move(*socket)), handler, limits);
      registry.add(connection);
      connection->start();
    });
  }

  beast::tcp_stream stream_;
  const std::filesystem::path web_root_;  // a copy: a session may outlive its listener
  RequestHandler handler_;
  ConnectionRegistry& registry_;
  ConnectionLimits limits_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
};

}  // namespace

bool same_origin(std::string_view origin, std::string_view host) {
  if (origin.empty()) return true;  // not a browser: lfctl, a script, a test
  return !host.empty() && origin == "http://" + std::string(host);
}

HttpListener::HttpListener(asio::io_context& io, HttpOptions options, RequestHandler handler,
                           ConnectionRegistry& registry, ConnectionLimits limits)
    : io_(io),
      options_(std::move(options)),
      acceptor_(listening_acceptor(io, options_.address, options_.port, "--http")),
      retry_(io),
      handler_(std::move(handler)),
      registry_(registry),
      limits_(limits) {
  accept();
}

unsigned short HttpListener::port() const {
  return acceptor_.local_endpoint().port();
}

void HttpListener::accept() {
  acceptor_.async_accept(asio::make_strand(io_),
                         [this](beast::error_code error, tcp::socket socket) {
                           if (error) return retry_accept(retry_, error, [this] { accept(); });
                           beast::error_code ignored;
                           socket.set_option(tcp::no_delay(true), ignored);
                           std::make_shared<HttpSession>(std::move(socket), options_.web_root,
                                                         handler_, registry_, limits_)
                               ->read();
                           accept();
                         });
}

void HttpListener::stop() {
  beast::error_code ignored;
  acceptor_.close(ignored);
}

}  // namespace lf::server
