#include "lmcp/tcp.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace mtmr {
namespace lmcp {
namespace {

bool SystemError(const std::string& what, Error* error) {
  error->location = Location{};
  error->message = what + ": " + std::strerror(errno);
  return false;
}

// Waits until fd is readable; false on timeout (errno 0) or error.
bool WaitReadable(int fd, int timeout_ms, bool* ready, Error* error) {
  pollfd p{};
  p.fd = fd;
  p.events = POLLIN;
  while (true) {
    const int n = ::poll(&p, 1, timeout_ms);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return SystemError("poll", error);
    *ready = n > 0;
    return true;
  }
}

}  // namespace

TcpStream::TcpStream(TcpStream&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

TcpStream& TcpStream::operator=(TcpStream&& other) noexcept {
  if (this != &other) {
    Close();
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

TcpStream::~TcpStream() { Close(); }

void TcpStream::Close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

std::optional<TcpStream> TcpStream::Connect(const std::string& host, int port, Error* error) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* addresses = nullptr;
  const std::string service = std::to_string(port);
  const int status = ::getaddrinfo(host.c_str(), service.c_str(), &hints, &addresses);
  if (status != 0) {
    error->message = "cannot resolve " + host + ": " + ::gai_strerror(status);
    return std::nullopt;
  }
  std::string last_error = "no address";
  for (addrinfo* a = addresses; a != nullptr; a = a->ai_next) {
    const int fd = ::socket(a->ai_family, a->ai_socktype, a->ai_protocol);
    if (fd < 0) {
      last_error = std::strerror(errno);
      continue;
    }
    if (::connect(fd, a->ai_addr, a->ai_addrlen) == 0) {
      ::freeaddrinfo(addresses);
      const int one = 1;
      ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
      return TcpStream(fd);
    }
    last_error = std::strerror(errno);
    ::close(fd);
  }
  ::freeaddrinfo(addresses);
  error->message = "cannot connect to " + host + ":" + service + ": " + last_error;
  return std::nullopt;
}

bool TcpStream::SendAll(std::string_view bytes, Error* error) {
  while (!bytes.empty()) {
    const ssize_t n = ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return SystemError("send", error);
    bytes.remove_prefix(static_cast<size_t>(n));
  }
  return true;
}

bool TcpStream::Receive(int timeout_ms, std::string* out, bool* closed, Error* error) {
  *closed = false;
  bool ready = false;
  if (!WaitReadable(fd_, timeout_ms, &ready, error)) return false;
  if (!ready) return true;
  char buffer[65536];
  while (true) {
    const ssize_t n = ::recv(fd_, buffer, sizeof(buffer), 0);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return SystemError("recv", error);
    if (n == 0) {
      *closed = true;
      return true;
    }
    out->append(buffer, static_cast<size_t>(n));
    return true;
  }
}

TcpListener::TcpListener(TcpListener&& other) noexcept : fd_(other.fd_), port_(other.port_) {
  other.fd_ = -1;
}

TcpListener& TcpListener::operator=(TcpListener&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    port_ = other.port_;
    other.fd_ = -1;
  }
  return *this;
}

TcpListener::~TcpListener() {
  if (fd_ >= 0) ::close(fd_);
}

std::optional<TcpListener> TcpListener::ListenLoopback(int port, Error* error) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) {
    SystemError("socket", error);
    return std::nullopt;
  }
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = htons(static_cast<uint16_t>(port));
  socklen_t length = sizeof(address);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0 ||
      ::listen(fd, 4) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
    SystemError("listen on port " + std::to_string(port), error);
    ::close(fd);
    return std::nullopt;
  }
  return TcpListener(fd, ntohs(address.sin_port));
}

std::optional<TcpStream> TcpListener::Accept(int timeout_ms, Error* error) {
  bool ready = false;
  if (!WaitReadable(fd_, timeout_ms, &ready, error)) return std::nullopt;
  if (!ready) {
    error->message = "no client connected within " + std::to_string(timeout_ms) + " ms";
    return std::nullopt;
  }
  const int fd = ::accept(fd_, nullptr, nullptr);
  if (fd < 0) {
    SystemError("accept", error);
    return std::nullopt;
  }
  return TcpStream(fd);
}

std::optional<LmcpConnection> LmcpConnection::Connect(const std::string& host, int port,
                                                      Error* error, size_t max_frame_size) {
  std::optional<TcpStream> stream = TcpStream::Connect(host, port, error);
  if (!stream) return std::nullopt;
  return LmcpConnection(std::move(*stream), host + ":" + std::to_string(port), max_frame_size);
}

bool LmcpConnection::Send(const Message& message, Error* error) {
  return stream_.SendAll(EncodeFrame(message), error);
}

bool LmcpConnection::Poll(int timeout_ms, std::vector<ReadResult>* results, Error* error) {
  std::string bytes;
  bool closed = false;
  if (!closed_ && !stream_.Receive(timeout_ms, &bytes, &closed, error)) return false;
  reader_.Feed(bytes);
  ReadResult result;
  while (reader_.Next(&result)) results->push_back(std::move(result));
  if (closed && !closed_) {
    closed_ = true;
    if (reader_.Finish(&result)) results->push_back(std::move(result));
  }
  return true;
}

}  // namespace lmcp
}  // namespace mtmr
