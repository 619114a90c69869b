#pragma once
// The network side of `walksim serve`: HTTP for the console's files and a WebSocket at /ws,
// by Boost.Beast on one network thread of its own. It knows nothing of the simulation: a
// Handler hears each connection open, speak and close (on the network thread), and any thread
// may send to a connection: text is queued (a droppable one, the periodic state, is dropped
// when the client lags far behind), a frame replaces the one still waiting (frames are
// dropped, never queued, for a slow client).
//
// The door: a token (when set) is asked of every request, the page's and the socket's
// (`?token=...`); a socket upgrade from a browser page of another origin is refused; a request
// larger than a few KiB, or a message larger than the hard limit, closes its connection.
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace walksim::web {

struct StaticFile {
  std::string type;       // its Content-Type
  std::string_view body;  // kept alive by the caller for the server's lifetime
};

struct ServerOptions {
  std::string address = "127.0.0.1";
  uint16_t port = 8080;                       // 0: any free port (port() says which)
  std::string token;                          // empty: none asked
  std::vector<std::string> origins;           // Origin values allowed besides the server's own
  size_t hard_message_limit = 4 << 20;        // a larger WebSocket message closes the connection
  std::map<std::string, StaticFile> files;    // by request path ("/" too)
};

class Handler {
 public:
  virtual ~Handler() = default;
  // The network thread's calls, in each connection's order.
  virtual void onOpen(int client, const std::string& peer) = 0;
  virtual void onMessage(int client, std::string_view data, bool text) = 0;
  virtual void onClose(int client) = 0;
};

struct SendStats {
  uint64_t texts = 0, texts_dropped = 0, frames = 0, frames_dropped = 0, bytes = 0;
};

class WebServer {
 public:
  // Binds and listens; throws std::invalid_argument naming the address when it cannot.
  WebServer(const ServerOptions& o, Handler& handler);
  ~WebServer();  // closes every connection and joins the network thread
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  uint16_t port() const;
  // Any thread. An unknown or closed client: nothing happens.
  void send(int client, std::shared_ptr<const std::string> text, bool droppable = false);
  // A binary frame with the text that announces it (sent just before it); replaces a frame
  // of that client still waiting.
  void sendFrame(int client, std::shared_ptr<const std::string> announce, std::shared_ptr<const std::string> bytes);
  SendStats stats() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// Whether an address is a loopback one (127.0.0.0/8, ::1, localhost).
bool isLoopback(const std::string& address);

}  // namespace walksim::web
