#include "tests/engine/print/loopback_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <stdexcept>

namespace headscan::test {

namespace {

int bindLoopback(int& port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0)
    throw std::runtime_error("bind failed");
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  port = ntohs(a.sin_port);
  return fd;
}

std::string lower(std::string s) {
  for (auto& c : s)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

void parseMultipart(HttpRequest& r) {
  const std::string ct = r.headers["content-type"];
  const auto b = ct.find("boundary=");
  if (b == std::string::npos) return;
  std::string boundary = ct.substr(b + 9);
  if (!boundary.empty() && boundary.front() == '"')
    boundary = boundary.substr(1, boundary.size() - 2);
  const std::string delim = "--" + boundary;
  std::size_t pos = r.body.find(delim);
  while (pos != std::string::npos) {
    pos += delim.size();
    if (r.body.compare(pos, 2, "--") == 0) break;
    pos += 2;  // CRLF
    const auto headEnd = r.body.find("\r\n\r\n", pos);
    if (headEnd == std::string::npos) break;
    const std::string head = r.body.substr(pos, headEnd - pos);
    const auto next = r.body.find("\r\n" + delim, headEnd + 4);
    if (next == std::string::npos) break;
    HttpRequest::Part part;
    part.content = r.body.substr(headEnd + 4, next - headEnd - 4);
    std::string name;
    const auto n = head.find("name=\"");
    if (n != std::string::npos) name = head.substr(n + 6, head.find('"', n + 6) - n - 6);
    const auto f = head.find("filename=\"");
    if (f != std::string::npos)
      part.filename = head.substr(f + 10, head.find('"', f + 10) - f - 10);
    r.parts[name] = part;
    pos = next + 2;
  }
}

}  // namespace

int unusedLoopbackPort() {
  int port = 0;
  const int fd = bindLoopback(port);
  ::close(fd);
  return port;
}

LoopbackHttpServer::LoopbackHttpServer(std::function<HttpResponse(const HttpRequest&)> handler)
    : handler_(std::move(handler)) {
  fd_ = bindLoopback(port_);
  ::listen(fd_, 8);
  thread_ = std::thread([this] { loop(); });
}

LoopbackHttpServer::~LoopbackHttpServer() {
  stop_ = true;
  thread_.join();
  ::close(fd_);
}

void LoopbackHttpServer::loop() {
  while (!stop_) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) continue;
    const int c = ::accept(fd_, nullptr, nullptr);
    if (c < 0) continue;
    std::string data;
    char buf[65536];
    HttpRequest req;
    std::size_t headerEnd = std::string::npos, need = 0;
    const auto start = std::chrono::steady_clock::now();
    while (!stop_ && std::chrono::steady_clock::now() - start < std::chrono::seconds(20)) {
      pollfd q{c, POLLIN, 0};
      if (::poll(&q, 1, 50) <= 0) continue;
      const ssize_t n = ::recv(c, buf, sizeof buf, 0);
      if (n <= 0) break;
      data.append(buf, static_cast<std::size_t>(n));
      if (headerEnd == std::string::npos) {
        headerEnd = data.find("\r\n\r\n");
        if (headerEnd == std::string::npos) continue;
        std::size_t lineEnd = data.find("\r\n");
        const std::string first = data.substr(0, lineEnd);
        req.method = first.substr(0, first.find(' '));
        req.path = first.substr(first.find(' ') + 1, first.rfind(' ') - first.find(' ') - 1);
        std::size_t pos = lineEnd + 2;
        while (pos < headerEnd) {
          const std::size_t e = data.find("\r\n", pos);
          const std::string line = data.substr(pos, e - pos);
          const auto colon = line.find(':');
          if (colon != std::string::npos) {
            std::string v = line.substr(colon + 1);
            v.erase(0, v.find_first_not_of(' '));
            req.headers[lower(line.substr(0, colon))] = v;
          }
          pos = e + 2;
        }
        need = req.headers.count("content-length") ? std::stoul(req.headers["content-length"]) : 0;
      }
      if (data.size() >= headerEnd + 4 + need) break;
    }
    if (headerEnd != std::string::npos) {
      req.body = data.substr(headerEnd + 4, need);
      parseMultipart(req);
      ++requests_;
      const HttpResponse res = handler_(req);
      if (res.never_answer) {
        while (!stop_) {
          pollfd q{c, POLLIN, 0};
          if (::poll(&q, 1, 50) > 0 && ::recv(c, buf, sizeof buf, 0) <= 0) break;
        }
      } else {
        const std::string out = "HTTP/1.1 " + std::to_string(res.status) +
                                " X\r\nContent-Type: application/json\r\n" +
                                "Content-Length: " + std::to_string(res.body.size()) +
                                "\r\nConnection: close\r\n\r\n" + res.body;
        ::send(c, out.data(), out.size(), MSG_NOSIGNAL);
      }
    }
    ::close(c);
  }
}

}  // namespace headscan::test
