// Minimal blocking-with-timeout TCP over POSIX sockets, and an LMCP
// connection on top: what the OpenAMASE bridge needs (AMASE listens on port
// 5555 and streams framed CMASI messages; the client answers on the same
// connection).
//
//   Error error;
//   std::optional<LmcpConnection> amase =
//       LmcpConnection::Connect("localhost", 5555, &error);
//   amase->Send(MakeMessage(ToObject(command)), &error);
//   std::vector<ReadResult> results;
//   amase->Poll(100, &results, &error);  // Waits up to 100 ms.
#ifndef MTMR_LMCP_TCP_H_
#define MTMR_LMCP_TCP_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lmcp/codec.h"
#include "lmcp/frame_reader.h"
#include "mtmr/error.h"

namespace mtmr {
namespace lmcp {

// An owned, connected socket (move-only; closed on destruction).
class TcpStream {
 public:
  explicit TcpStream(int fd) : fd_(fd) {}
  TcpStream(TcpStream&& other) noexcept;
  TcpStream& operator=(TcpStream&& other) noexcept;
  TcpStream(const TcpStream&) = delete;
  TcpStream& operator=(const TcpStream&) = delete;
  ~TcpStream();

  // Connects to host:port (name or address, IPv4 or IPv6).
  static std::optional<TcpStream> Connect(const std::string& host, int port, Error* error);

  // Writes all bytes (no SIGPIPE on a closed peer).
  bool SendAll(std::string_view bytes, Error* error);
  // Waits up to `timeout_ms` (-1: forever) for data and appends what is
  // available to *out.  *closed becomes true when the peer has closed the
  // connection.  Returns false on a socket error.
  bool Receive(int timeout_ms, std::string* out, bool* closed, Error* error);
  void Close();
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

// A listening socket, for tests and local tools.
class TcpListener {
 public:
  TcpListener(TcpListener&& other) noexcept;
  TcpListener& operator=(TcpListener&& other) noexcept;
  TcpListener(const TcpListener&) = delete;
  TcpListener& operator=(const TcpListener&) = delete;
  ~TcpListener();

  // Listens on the IPv4 loopback; port 0 picks a free port (see port()).
  static std::optional<TcpListener> ListenLoopback(int port, Error* error);
  int port() const { return port_; }
  // Waits up to `timeout_ms` (-1: forever) for a client.
  std::optional<TcpStream> Accept(int timeout_ms, Error* error);

 private:
  TcpListener(int fd, int port) : fd_(fd), port_(port) {}
  int fd_ = -1;
  int port_ = 0;
};

// Framed LMCP messages over a TcpStream.
class LmcpConnection {
 public:
  // Frames whose body is longer than `max_frame_size` bytes are reported
  // (ReadError::kOversized) and skipped (FrameReader).
  LmcpConnection(TcpStream stream, std::string source,
                 size_t max_frame_size = FrameReader::kDefaultMaxBodySize)
      : stream_(std::move(stream)), reader_(std::move(source), max_frame_size) {}

  static std::optional<LmcpConnection> Connect(
      const std::string& host, int port, Error* error,
      size_t max_frame_size = FrameReader::kDefaultMaxBodySize);

  bool Send(const Message& message, Error* error);
  // Waits up to `timeout_ms` for bytes, then appends every complete message
  // or framing error to *results.  When the peer has closed, also reports a
  // truncated last frame and sets closed().  Returns false on socket errors.
  bool Poll(int timeout_ms, std::vector<ReadResult>* results, Error* error);
  bool closed() const { return closed_; }

 private:
  TcpStream stream_;
  FrameReader reader_;
  bool closed_ = false;
};

}  // namespace lmcp
}  // namespace mtmr

#endif  // MTMR_LMCP_TCP_H_
