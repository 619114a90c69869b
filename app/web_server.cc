#include "app/web_server.h"

#include <atomic>
#include <chrono>
#include <deque>
#include <optional>
#include <stdexcept>
#include <thread>
#include <utility>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

namespace walksim::web {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using Message = std::shared_ptr<const std::string>;

namespace {

// A lagging client's backlog: past this many periodic messages waiting, new ones are dropped;
// past kMaxQueued of any kind it is beyond help and is disconnected.
constexpr size_t kDroppableBacklog = 32, kMaxQueued = 4096;

// Equal strings, in a time that does not tell how much of a guess was right.
bool sameSecret(std::string_view given, std::string_view secret) {
  if (given.size() != secret.size() || secret.empty()) return false;
  unsigned char diff = 0;
  for (size_t i = 0; i < secret.size(); ++i) diff |= static_cast<unsigned char>(given[i] ^ secret[i]);
  return diff == 0;
}

std::string queryValue(std::string_view target, std::string_view key) {
  const size_t q = target.find('?');
  if (q == std::string_view::npos) return {};
  std::string_view rest = target.substr(q + 1);
  while (!rest.empty()) {
    const size_t amp = rest.find('&');
    const std::string_view kv = rest.substr(0, amp);
    const size_t eq = kv.find('=');
    if (eq != std::string_view::npos && kv.substr(0, eq) == key) return std::string(kv.substr(eq + 1));
    if (amp == std::string_view::npos) break;
    rest = rest.substr(amp + 1);
  }
  return {};
}

}  // namespace

struct WebServer::Impl {
  Impl(const ServerOptions& o, Handler& h) : opt(o), handler(h), acceptor(ioc) {}

  class WsSession;
  ServerOptions opt;
  Handler& handler;
  net::io_context ioc;
  tcp::acceptor acceptor;
  std::map<int, std::weak_ptr<WsSession>> sessions;  // network thread only
  int next_id = 1;
  std::atomic<int> open{0};
  std::atomic<uint64_t> texts{0}, texts_dropped{0}, frames{0}, frames_dropped{0}, bytes{0};
  std::thread thread;

  void accept();
  bool authorised(const http::request<http::string_body>& req) const {
    if (opt.token.empty()) return true;
    std::string given = queryValue(std::string_view(req.target().data(), req.target().size()), "token");
    const auto auth = req[http::field::authorization];
    if (given.empty() && auth.starts_with("Bearer ")) given = std::string(auth.substr(7));
    return sameSecret(given, opt.token);
  }
  // A browser says where its page came from; another site's page may not drive the robot.
  bool originAllowed(const http::request<http::string_body>& req) const {
    const auto origin = req[http::field::origin];
    if (origin.empty()) return true;  // not a browser: the token (if any) is the door
    const std::string own = "http://" + std::string(req[http::field::host]);
    if (origin == own) return true;
    for (const auto& o : opt.origins)
      if (origin == o) return true;
    return false;
  }
};

class WebServer::Impl::WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(Impl& server, tcp::socket&& socket, int id) : s_(server), ws_(std::move(socket)), id_(id) {}

  void start(http::request<http::string_body> req) {
    beast::get_lowest_layer(ws_).expires_never();
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.read_message_max(s_.opt.hard_message_limit);
    ws_.async_accept(req, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return;
      self->open_ = true;
      ++self->s_.open;
      self->s_.sessions[self->id_] = self;
      boost::system::error_code ignored;
      const auto peer = beast::get_lowest_layer(self->ws_).socket().remote_endpoint(ignored);
      self->s_.handler.onOpen(self->id_, ignored ? std::string("?") : peer.address().to_string() + ":" +
                                                                          std::to_string(peer.port()));
      self->read();
    });
  }

  void queueText(Message m, bool droppable) {
    if (!open_) return;
    if (droppable && queue_.size() >= kDroppableBacklog) {
      ++s_.texts_dropped;
      return;
    }
    if (queue_.size() >= kMaxQueued) return closeNow();
    queue_.push_back(std::move(m));
    pump();
  }
  void queueFrame(Message announce, Message bytes) {
    if (!open_) return;
    if (frame_bytes_) ++s_.frames_dropped;  // the waiting one is stale now
    frame_announce_ = std::move(announce);
    frame_bytes_ = std::move(bytes);
    pump();
  }
  void closeGently() {
    if (!open_ || closing_) return;
    closing_ = true;
    ws_.async_close(websocket::close_code::going_away, [self = shared_from_this()](beast::error_code) {});
  }

 private:
  void read() {
    ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, size_t n) {
      if (ec) return self->ended();
      const auto data = self->buffer_.data();
      self->s_.handler.onMessage(self->id_, std::string_view(static_cast<const char*>(data.data()), n),
                                 self->ws_.got_text());
      self->buffer_.consume(self->buffer_.size());
      self->read();
    });
  }
  // What goes next: a frame's bytes after its announcement, else the queue, else a frame.
  void pump() {
    if (writing_ || !open_ || closing_) return;
    Message m;
    bool text = true;
    if (sending_frame_) {
      m = std::move(sending_frame_);
      text = false;
    } else if (!queue_.empty()) {
      m = std::move(queue_.front());
      queue_.pop_front();
    } else if (frame_bytes_) {
      m = std::move(frame_announce_);
      sending_frame_ = std::move(frame_bytes_);
    } else {
      return;
    }
    writing_ = true;
    ws_.text(text);
    ws_.async_write(net::buffer(*m), [self = shared_from_this(), m, text](beast::error_code ec, size_t n) {
      self->writing_ = false;
      if (ec) return self->ended();
      self->s_.bytes += n;
      if (text) ++self->s_.texts;
      else ++self->s_.frames;
      self->pump();
    });
  }
  void closeNow() {
    boost::system::error_code ignored;
    beast::get_lowest_layer(ws_).socket().close(ignored);
  }
  void ended() {
    if (!open_) return;
    open_ = false;
    --s_.open;
    s_.sessions.erase(id_);
    s_.handler.onClose(id_);
  }

  Impl& s_;
  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer buffer_;
  const int id_;
  bool open_ = false, writing_ = false, closing_ = false;
  std::deque<Message> queue_;
  Message frame_announce_, frame_bytes_, sending_frame_;
};

namespace {

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(WebServer::Impl& s, tcp::socket&& socket) : s_(s), stream_(std::move(socket)) {}
  void start() { read(); }

 private:
  void read() {
    parser_.emplace();
    parser_->header_limit(8 * 1024);
    parser_->body_limit(1024);
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(stream_, buffer_, *parser_, [self = shared_from_this()](beast::error_code ec, size_t) {
      if (ec) {
        boost::system::error_code ignored;
        self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
        return;
      }
      self->onRequest(self->parser_->release());
    });
  }

  void onRequest(http::request<http::string_body> req) {
    const std::string_view target(req.target().data(), req.target().size());
    const std::string path(target.substr(0, target.find('?')));
    if (!s_.authorised(req)) return reply(req, http::status::unauthorized, "a token is required: ?token=TOKEN\n");
    if (websocket::is_upgrade(req)) {
      if (path != "/ws") return reply(req, http::status::not_found, "the WebSocket is at /ws\n");
      if (!s_.originAllowed(req))
        return reply(req, http::status::forbidden, "this origin may not open the socket (see --allow-origin)\n");
      const int id = s_.next_id++;
      std::make_shared<WebServer::Impl::WsSession>(s_, stream_.release_socket(), id)->start(std::move(req));
      return;
    }
    if (req.method() != http::verb::get && req.method() != http::verb::head)
      return reply(req, http::status::method_not_allowed, "only GET\n");
    const auto it = s_.opt.files.find(path);
    if (it == s_.opt.files.end()) return reply(req, http::status::not_found, "not found: " + path + "\n");
    reply(req, http::status::ok, std::string(it->second.body), it->second.type);
  }

  void reply(const http::request<http::string_body>& req, http::status status, std::string body,
             const std::string& type = "text/plain; charset=utf-8") {
    auto res = std::make_shared<http::response<http::string_body>>(status, req.version());
    res->set(http::field::server, "walksim");
    res->set(http::field::content_type, type);
    res->set(http::field::cache_control, "no-store");
    res->set("X-Content-Type-Options", "nosniff");
    res->set("Content-Security-Policy",
             "default-src 'self'; img-src 'self' blob: data:; connect-src 'self' ws: wss:; style-src 'self'");
    res->keep_alive(req.keep_alive());
    if (req.method() != http::verb::head) res->body() = std::move(body);
    res->prepare_payload();
    http::async_write(stream_, *res, [self = shared_from_this(), res](beast::error_code ec, size_t) {
      if (ec) return;
      if (!res->keep_alive()) {
        boost::system::error_code ignored;
        self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
        return;
      }
      self->read();
    });
  }

  WebServer::Impl& s_;
  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
};

}  // namespace

void WebServer::Impl::accept() {
  acceptor.async_accept(ioc, [this](beast::error_code ec, tcp::socket socket) {
    if (ec) {
      if (ec == net::error::operation_aborted) return;  // closing
    } else {
      std::make_shared<HttpSession>(*this, std::move(socket))->start();
    }
    accept();
  });
}

bool isLoopback(const std::string& address) {
  if (address == "localhost") return true;
  boost::system::error_code ec;
  const auto a = net::ip::make_address(address, ec);
  return !ec && a.is_loopback();
}

WebServer::WebServer(const ServerOptions& o, Handler& handler) : impl_(std::make_unique<Impl>(o, handler)) {
  Impl& s = *impl_;
  boost::system::error_code ec;
  const std::string host = o.address == "localhost" ? "127.0.0.1" : o.address;
  const auto addr = net::ip::make_address(host, ec);
  if (ec) throw std::invalid_argument("--listen " + o.address + ": expected an IP address (or localhost)");
  const tcp::endpoint ep(addr, o.port);
  const std::string where = "--listen " + o.address + ":" + std::to_string(o.port) + ": ";
  s.acceptor.open(ep.protocol(), ec);
  if (!ec) s.acceptor.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) s.acceptor.bind(ep, ec);
  if (!ec) s.acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec) throw std::invalid_argument(where + "cannot listen there (" + ec.message() + ")");
  s.accept();
  s.thread = std::thread([&s] { s.ioc.run(); });
}

WebServer::~WebServer() {
  Impl& s = *impl_;
  net::post(s.ioc, [&s] {
    boost::system::error_code ignored;
    s.acceptor.close(ignored);
    for (auto& [id, w] : s.sessions)
      if (auto p = w.lock()) p->closeGently();
  });
  // a moment for the close frames to go, then stop whatever is left
  for (int i = 0; i < 50 && s.open > 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  s.ioc.stop();
  s.thread.join();
}

uint16_t WebServer::port() const { return impl_->acceptor.local_endpoint().port(); }

void WebServer::send(int client, std::shared_ptr<const std::string> text, bool droppable) {
  Impl& s = *impl_;
  net::post(s.ioc, [&s, client, text = std::move(text), droppable]() mutable {
    const auto it = s.sessions.find(client);
    if (it == s.sessions.end()) return;
    if (auto p = it->second.lock()) p->queueText(std::move(text), droppable);
  });
}

void WebServer::sendFrame(int client, std::shared_ptr<const std::string> announce, std::shared_ptr<const std::string> bytes) {
  Impl& s = *impl_;
  net::post(s.ioc, [&s, client, announce = std::move(announce), bytes = std::move(bytes)]() mutable {
    const auto it = s.sessions.find(client);
    if (it == s.sessions.end()) return;
    if (auto p = it->second.lock()) p->queueFrame(std::move(announce), std::move(bytes));
  });
}

SendStats WebServer::stats() const {
  const Impl& s = *impl_;
  return {s.texts, s.texts_dropped, s.frames, s.frames_dropped, s.bytes};
}

}  // namespace walksim::web
