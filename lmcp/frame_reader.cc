#include "lmcp/frame_reader.h"

#include <utility>

namespace mtmr {
namespace lmcp {
namespace {

constexpr size_t kMaxDigits = 10;  // 2^32 - 1 has 10 decimal digits.

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

enum class NumberStatus { kOk, kNeedMore, kBad };

// Parses decimal digits at text[*pos] followed by `terminator`; on success
// advances *pos past the terminator.
NumberStatus ParseNumber(std::string_view text, size_t* pos, std::string_view terminator,
                         uint64_t* value) {
  size_t i = *pos;
  uint64_t v = 0;
  while (i < text.size() && IsDigit(text[i])) {
    if (i - *pos >= kMaxDigits) return NumberStatus::kBad;
    v = v * 10 + static_cast<uint64_t>(text[i] - '0');
    ++i;
  }
  if (i == text.size()) return NumberStatus::kNeedMore;
  if (i == *pos) return NumberStatus::kBad;
  const std::string_view rest = text.substr(i, terminator.size());
  if (rest != terminator.substr(0, rest.size())) return NumberStatus::kBad;
  if (rest.size() < terminator.size()) return NumberStatus::kNeedMore;
  *pos = i + terminator.size();
  *value = v;
  return NumberStatus::kOk;
}

}  // namespace

const char* ReadErrorName(ReadError kind) {
  switch (kind) {
    case ReadError::kNone: return "none";
    case ReadError::kGarbage: return "garbage";
    case ReadError::kBadFrame: return "bad frame";
    case ReadError::kOversized: return "oversized frame";
    case ReadError::kChecksum: return "checksum mismatch";
    case ReadError::kUndecodable: return "undecodable message";
    case ReadError::kTruncated: return "truncated frame";
  }
  return "?";
}

std::ostream& operator<<(std::ostream& os, const ReadResult& result) {
  os << "ReadResult{offset: " << result.offset << ", size: " << result.size << ", ";
  if (result.message) return os << *result.message << "}";
  return os << "error: " << result.error << "}";
}

FrameReader::FrameReader(std::string source, size_t max_body_size)
    : source_(std::move(source)), max_body_size_(max_body_size) {}

void FrameReader::Feed(std::string_view bytes) {
  if (start_ > 0 && start_ >= buffer_.size() / 2) {
    buffer_.erase(0, start_);
    start_ = 0;
  }
  buffer_.append(bytes);
}

std::string_view FrameReader::Pending() const { return std::string_view(buffer_).substr(start_); }

void FrameReader::Consume(size_t bytes) {
  start_ += bytes;
  consumed_ += bytes;
}

void FrameReader::MakeError(ReadError kind, uint64_t offset, size_t size,
                            const std::string& message,
                            ReadResult* result) const {
  *result = ReadResult();
  result->kind = kind;
  result->offset = offset;
  result->size = size;
  result->error.location.file = source_;
  result->error.message = "byte " + std::to_string(offset) + ": " + message;
}

bool FrameReader::Next(ReadResult* result) { return Parse(result) == Step::kDone; }

FrameReader::Step FrameReader::Parse(ReadResult* result) {
  while (true) {
    std::string_view pending = Pending();
    // Look for a frame start, skipping anything else.  In a run of "+="
    // pairs the frame starts at the last marker (SIZE starts with a digit).
    size_t marker = pending.find(kFrameStart);
    bool another_pair_may_follow = false;
    if (marker != std::string_view::npos) {
      constexpr std::string_view kPair = "+=";
      while (pending.substr(marker + kFrameStart.size(), kPair.size()) == kPair) {
        marker += kPair.size();
      }
      const std::string_view after = pending.substr(marker + kFrameStart.size());
      // Perhaps another pair follows: skip what is before the marker (it is
      // not a frame start either way), then wait and see.
      another_pair_may_follow = !after.empty() && after.size() < kPair.size() &&
                                kPair.substr(0, after.size()) == after;
    }
    if (marker != 0) {
      // Keep a tail that may be the beginning of a marker.
      size_t skip = marker;
      if (marker == std::string_view::npos) {
        skip = pending.size() >= kFrameStart.size() - 1 ? pending.size() - (kFrameStart.size() - 1)
                                                        : 0;
        while (skip < pending.size() &&
               kFrameStart.substr(0, pending.size() - skip) != pending.substr(skip)) {
          ++skip;
        }
      }
      if (skip > 0) {
        if (!resyncing_) {
          if (garbage_size_ == 0) garbage_offset_ = consumed_;
          garbage_size_ += skip;
        }
        Consume(skip);
      }
      if (marker == std::string_view::npos) return Step::kNeedMore;
      pending = Pending();
    }
    if (another_pair_may_follow) return Step::kNeedMore;
    resyncing_ = false;
    const uint64_t frame_offset = consumed_;
    // A bad frame: report it and resume the search one byte further on.
    auto bad_frame = [&](const std::string& message, ReadError kind = ReadError::kBadFrame) {
      MakeError(kind, frame_offset, 1, message + "; skipping to the next frame", result);
      Consume(1);
      resyncing_ = true;
      return Step::kDone;
    };
    size_t pos = kFrameStart.size();
    uint64_t body_size = 0;
    const NumberStatus size_status = ParseNumber(pending, &pos, kSizeEnd, &body_size);
    if (size_status == NumberStatus::kNeedMore) return Step::kNeedMore;
    // Skipped bytes are reported once the frame start is certain.
    if (garbage_size_ > 0) {
      MakeError(ReadError::kGarbage, garbage_offset_, garbage_size_,
                "skipped " + std::to_string(garbage_size_) + " bytes that are not part of a frame",
                result);
      garbage_size_ = 0;
      return Step::kDone;
    }
    switch (size_status) {
      case NumberStatus::kNeedMore:
        return Step::kNeedMore;
      case NumberStatus::kBad:
        return bad_frame("bad frame size (expected decimal digits and \"" + std::string(kSizeEnd) +
                         "\")");
      case NumberStatus::kOk:
        break;
    }
    if (body_size > max_body_size_) {
      return bad_frame("frame size " + std::to_string(body_size) + " exceeds the limit of " +
                       std::to_string(max_body_size_) + " bytes",
                       ReadError::kOversized);
    }
    const size_t body_start = pos;
    const size_t body_end = body_start + body_size;
    if (pending.size() < body_end + kBodyEnd.size()) return Step::kNeedMore;
    if (pending.substr(body_end, kBodyEnd.size()) != kBodyEnd) {
      return bad_frame("no \"" + std::string(kBodyEnd) + "\" after the " +
                       std::to_string(body_size) +
                       "-byte body the frame size announces (bad size or "
                       "truncated frame)");
    }
    pos = body_end + kBodyEnd.size();
    uint64_t checksum = 0;
    switch (ParseNumber(pending, &pos, kFrameEnd, &checksum)) {
      case NumberStatus::kNeedMore:
        return Step::kNeedMore;
      case NumberStatus::kBad:
        return bad_frame("bad frame checksum (expected decimal digits and \"" +
                         std::string(kFrameEnd) + "\")");
      case NumberStatus::kOk:
        break;
    }
    const std::string_view body = pending.substr(body_start, body_size);
    const size_t frame_size = pos;
    const uint32_t sum = ByteSum(body);
    if (checksum != sum) {
      // The frame is well delimited: skip all of it.
      MakeError(ReadError::kChecksum, frame_offset, frame_size,
                "frame checksum " + std::to_string(checksum) +
                    " does not match the body's byte sum " + std::to_string(sum) +
                    "; frame skipped",
                result);
      Consume(frame_size);
      return Step::kDone;
    }
    Message message;
    std::string error;
    if (!DecodeFrameBody(body, &message, &error)) {
      MakeError(ReadError::kUndecodable, frame_offset, frame_size, error + "; frame skipped",
                result);
      Consume(frame_size);
      return Step::kDone;
    }
    *result = ReadResult();
    result->message = std::move(message);
    result->offset = frame_offset;
    result->size = frame_size;
    Consume(frame_size);
    return Step::kDone;
  }
}

bool FrameReader::Finish(ReadResult* result) {
  const size_t left = buffered();
  if (left == 0 && garbage_size_ == 0) return false;
  const uint64_t offset = garbage_size_ > 0 ? garbage_offset_ : consumed_;
  const size_t size = garbage_size_ + left;
  const bool starts_frame = left > 0 && Pending().substr(0, 1) == "+";
  MakeError(ReadError::kTruncated, offset, size,
            std::to_string(size) + (starts_frame && garbage_size_ == 0
                                        ? " bytes of a truncated frame at the end of the stream"
                                        : " bytes left over at the end of the stream"),
            result);
  Consume(left);
  garbage_size_ = 0;
  resyncing_ = false;
  buffer_.clear();
  start_ = 0;
  return true;
}

}  // namespace lmcp
}  // namespace mtmr
