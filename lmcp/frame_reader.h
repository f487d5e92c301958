// Incremental reader of framed LMCP messages from a byte stream (a TCP
// socket, a capture file): feed it bytes as they arrive, pop decoded messages
// and errors.  Bad input never desynchronises it: after garbage, a bad size,
// a missing marker, a checksum mismatch or an undecodable body it reports one
// error and resumes at the next frame start marker.
//
//   FrameReader reader("amase:5555");
//   reader.Feed(bytes);
//   ReadResult result;
//   while (reader.Next(&result)) {
//     if (result.message) Handle(*result.message); else Log(result.error);
//   }
//   ...
//   if (reader.Finish(&result)) Log(result.error);  // A truncated last frame.
#ifndef MTMR_LMCP_FRAME_READER_H_
#define MTMR_LMCP_FRAME_READER_H_

#include <cstddef>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "lmcp/codec.h"
#include "mtmr/error.h"

namespace mtmr {
namespace lmcp {

// What was wrong with the bytes a failed ReadResult covers.
enum class ReadError {
  kNone,         // Not an error: a message.
  kGarbage,      // Bytes outside any frame (before a frame start marker).
  kBadFrame,     // A frame start whose size, markers or checksum text is malformed.
  kOversized,    // A frame announcing a body longer than the reader's limit.
  kChecksum,     // A well-delimited frame whose checksum does not match its body.
  kUndecodable,  // A well-formed frame whose body is not a valid LMCP message.
  kTruncated,    // Bytes left at the end of the stream (Finish).
};
const char* ReadErrorName(ReadError kind);  // "garbage", "bad frame", ...

struct ReadResult {
  std::optional<Message> message;  // Set on success ...
  Error error;                     // ... otherwise the error ...
  ReadError kind = ReadError::kNone;  // ... and its kind.
  uint64_t offset = 0;             // Stream offset where the frame (or bad bytes) began.
  size_t size = 0;                 // Bytes of the stream the result covers.
  bool ok() const { return message.has_value(); }
};

std::ostream& operator<<(std::ostream& os, const ReadResult& result);

class FrameReader {
 public:
  // `source` names the stream in error locations; a frame body longer than
  // `max_body_size` bytes is reported (kOversized) and skipped without being
  // buffered, so the reader never holds much more than `max_body_size` plus
  // the last Feed.
  explicit FrameReader(std::string source = "<stream>", size_t max_body_size = kDefaultMaxBodySize);

  static constexpr size_t kDefaultMaxBodySize = 16 << 20;

  // Appends bytes read from the stream.
  void Feed(std::string_view bytes);
  // Pops the next message or error; returns false when more bytes are needed.
  bool Next(ReadResult* result);
  // At the end of the stream, after Next returned false: reports bytes left
  // over (a truncated frame or trailing garbage) as one error and clears them.
  // Returns false when nothing was left.
  bool Finish(ReadResult* result);

  // Bytes received but not yet consumed.
  size_t buffered() const { return buffer_.size() - start_; }
  // Stream offset of the next unconsumed byte.
  uint64_t offset() const { return consumed_; }

 private:
  enum class Step { kNeedMore, kDone };
  Step Parse(ReadResult* result);
  void Consume(size_t bytes);
  void MakeError(ReadError kind, uint64_t offset, size_t size, const std::string& message,
                 ReadResult* result) const;
  std::string_view Pending() const;

  std::string source_;
  size_t max_body_size_;
  std::string buffer_;
  size_t start_ = 0;       // First unconsumed byte in buffer_.
  uint64_t consumed_ = 0;  // Stream offset of buffer_[start_].
  // Bytes skipped while looking for a frame start that no error covers yet.
  uint64_t garbage_offset_ = 0;
  size_t garbage_size_ = 0;
  bool resyncing_ = false;  // Skipped bytes belong to the last error.
};

}  // namespace lmcp
}  // namespace mtmr

#endif  // MTMR_LMCP_FRAME_READER_H_
