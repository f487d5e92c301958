// Helpers shared by the LMCP, AMASE export and AMASE bridge tests: the
// OpenAMASE reference data of ../shared/lmcp, reading frames from bytes, and
// a loopback server that plays AMASE (or any LMCP peer) for one client.
#ifndef MTMR_TESTS_LMCP_TEST_UTIL_H_
#define MTMR_TESTS_LMCP_TEST_UTIL_H_

#include <gtest/gtest.h>
#include <sys/socket.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "lmcp/codec.h"
#include "lmcp/frame_reader.h"
#include "lmcp/tcp.h"

namespace mtmr {
namespace lmcp {
namespace testing {

// The folder of the OpenAMASE reference data (MTMR_LMCP_SHARED_DIR).
inline const std::string& SharedDir() {
  static const std::string dir = MTMR_LMCP_SHARED_DIR;
  return dir;
}

// The contents of a shared reference file, or nullopt when it is absent.
inline std::optional<std::string> SharedFile(const std::string& name) {
  std::ifstream file(SharedDir() + "/" + name, std::ios::binary);
  if (!file) return std::nullopt;
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// Feeds `bytes` in chunks of `chunk` bytes (0: all at once) and collects
// every result, including the one Finish reports.
inline std::vector<ReadResult> ReadAll(const std::string& bytes, size_t chunk = 0) {
  FrameReader reader("test");
  std::vector<ReadResult> results;
  ReadResult result;
  const size_t step = chunk == 0 ? std::max<size_t>(bytes.size(), 1) : chunk;
  for (size_t i = 0; i < bytes.size(); i += step) {
    reader.Feed(std::string_view(bytes).substr(i, step));
    while (reader.Next(&result)) results.push_back(result);
  }
  if (reader.Finish(&result)) results.push_back(result);
  return results;
}

// A port on the loopback interface nobody listens on (it was free a moment ago).
inline int FreePort() {
  Error error;
  std::optional<TcpListener> listener = TcpListener::ListenLoopback(0, &error);
  return listener ? listener->port() : 1;
}

// A loopback TCP server for one client, on its own thread: accepts the
// client, runs the test's script (which sends what the peer would), then
// either half-closes (the client sees the peer close) or keeps the
// connection open, and in both cases reads what the client sends until the
// client closes its end.  Every frame the client sends is decoded and kept.
//
//   LoopbackServer amase;
//   amase.Start([&](LoopbackServer* self, TcpStream* client) {
//     self->Send(client, EncodeFrame(MakeMessage(ToObject(status))));
//   });
//   RunClient(amase.port());
//   const std::vector<Message>& received = amase.Join();
class LoopbackServer {
 public:
  using Script = std::function<void(LoopbackServer*, TcpStream*)>;
  enum class AfterScript { kHalfClose, kKeepOpen };

  // Listens on 127.0.0.1:port (0: a free port).
  explicit LoopbackServer(int port = 0) {
    Error error;
    listener_ = TcpListener::ListenLoopback(port, &error);
    EXPECT_TRUE(listener_.has_value()) << error.message;
  }
  ~LoopbackServer() {
    if (thread_.joinable()) thread_.join();
  }
  LoopbackServer(const LoopbackServer&) = delete;
  LoopbackServer& operator=(const LoopbackServer&) = delete;

  int port() const { return listener_ ? listener_->port() : 0; }

  void Start(Script script, AfterScript after = AfterScript::kHalfClose) {
    thread_ = std::thread([this, script, after] {
      if (!listener_) return;
      Error e;
      std::optional<TcpStream> client = listener_->Accept(20000, &e);
      if (!client) return Fail("accept: " + e.message);
      script(this, &*client);
      if (after == AfterScript::kHalfClose) ::shutdown(client->fd(), SHUT_WR);
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
      while (!client_closed_ && std::chrono::steady_clock::now() < deadline) {
        if (!Drain(&*client, 200)) break;
      }
      if (!client_closed_) Fail("the client did not close the connection");
      ReadResult result;
      if (reader_.Finish(&result)) Fail("truncated: " + result.error.ToString());
    });
  }

  // Sends bytes, then reads whatever the client sent meanwhile.
  // Once the client has gone (it may stop reading and close at any time),
  // sending does nothing.
  void Send(TcpStream* client, std::string_view bytes) {
    if (client_closed_) return;
    Error e;
    if (!client->SendAll(bytes, &e)) {
      client_closed_ = true;  // The client closed (EPIPE, ECONNRESET).
      return;
    }
    Drain(client, 0);
  }

  // Sends `bytes` in uneven pieces (1, 4, 13, ... bytes), as TCP may
  // deliver them.
  void SendInPieces(TcpStream* client, std::string_view bytes, size_t first = 1) {
    size_t sent = 0, piece = first;
    while (sent < bytes.size()) {
      const size_t n = std::min(piece, bytes.size() - sent);
      Send(client, bytes.substr(sent, n));
      sent += n;
      piece = piece * 3 % 5000 + 1;
    }
  }

  // Reads for `milliseconds` (or until the client closes), sending nothing.
  void Hold(TcpStream* client, int milliseconds) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::milliseconds(milliseconds);
    while (!client_closed_ && std::chrono::steady_clock::now() < deadline) {
      if (!Drain(client, 50)) return;
    }
  }

  // Reads until `count` messages arrived or `milliseconds` passed.
  void WaitForMessages(TcpStream* client, size_t count, int milliseconds) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::milliseconds(milliseconds);
    while (received_.size() < count && !client_closed_ &&
           std::chrono::steady_clock::now() < deadline) {
      if (!Drain(client, 50)) return;
    }
  }

  // The messages received; waits for the server thread to end.
  const std::vector<Message>& Join() {
    if (thread_.joinable()) thread_.join();
    return received_;
  }
  // Problems on the server side (after Join).
  const std::vector<std::string>& failures() const { return failures_; }
  // Frames from the client that did not decode.
  int bad_frames() const { return bad_frames_; }

 private:
  void Fail(const std::string& what) { failures_.push_back(what); }

  bool Drain(TcpStream* client, int timeout_ms) {
    if (client_closed_) return false;
    Error e;
    std::string bytes;
    bool closed = false;
    if (!client->Receive(timeout_ms, &bytes, &closed, &e)) {
      // A client that closes with our bytes unread resets the connection.
      if (e.message.find("reset") == std::string::npos) Fail("receive: " + e.message);
      client_closed_ = true;
      return false;
    }
    client_closed_ = closed;
    reader_.Feed(bytes);
    ReadResult result;
    while (reader_.Next(&result)) {
      if (result.ok()) {
        received_.push_back(*result.message);
      } else {
        ++bad_frames_;
        Fail("bad frame from the client: " + result.error.ToString());
      }
    }
    return true;
  }

  std::optional<TcpListener> listener_;
  std::thread thread_;
  FrameReader reader_{"client"};
  std::vector<Message> received_;
  std::vector<std::string> failures_;
  int bad_frames_ = 0;
  bool client_closed_ = false;
};

}  // namespace testing
}  // namespace lmcp
}  // namespace mtmr

// Declares `variable` with the shared file `name`, or skips the test when the
// reference data is absent.
#define MTMR_REQUIRE_SHARED(variable, name)                                      \
  std::optional<std::string> variable = ::mtmr::lmcp::testing::SharedFile(name); \
  if (!variable) {                                                               \
    GTEST_SKIP() << "reference data " << ::mtmr::lmcp::testing::SharedDir()      \
                 << "/" << name << " is absent (the OpenAMASE material of "      \
                 << "../shared/lmcp)";                                           \
  }

#endif  // MTMR_TESTS_LMCP_TEST_UTIL_H_
