#pragma once
// A tiny HTTP/1.1 server on 127.0.0.1 (ephemeral port) for upload tests: one
// request per connection, the handler decides the answer. It parses just
// what OctoPrint's and Moonraker's upload endpoints receive: headers, a
// Content-Length body and multipart/form-data.

#include <atomic>
#include <functional>
#include <map>
#include <string>
#include <thread>

namespace headscan::test {

struct HttpRequest {
  std::string method, path;
  std::map<std::string, std::string> headers;  // lower-case names
  std::string body;
  struct Part {
    std::string filename;
    std::string content;
  };
  std::map<std::string, Part> parts;  // multipart fields by name
};

struct HttpResponse {
  int status = 200;
  std::string body;
  bool never_answer = false;  // hold the connection open without a reply
};

class LoopbackHttpServer {
 public:
  explicit LoopbackHttpServer(std::function<HttpResponse(const HttpRequest&)> handler);
  ~LoopbackHttpServer();
  int port() const { return port_; }
  int requests() const { return requests_.load(); }

 private:
  void loop();
  std::function<HttpResponse(const HttpRequest&)> handler_;
  int fd_ = -1;
  int port_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<int> requests_{0};
  std::thread thread_;
};

/// A port on 127.0.0.1 with nothing listening (bound, then released).
int unusedLoopbackPort();

}  // namespace headscan::test
