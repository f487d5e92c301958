// libFuzzer target: what arrives over the bridge's socket is untrusted.  The
// input is fed, in chunks whose size its first byte picks, to an
// lmcp::FrameReader with a small frame-size limit; every message decoded is
// re-encoded and decoded again and read through the typed CMASI views; the
// input is also decoded as a bare LMCP message.  Findings: a crash, a
// sanitizer report, an allocation beyond libFuzzer's limit, or a broken
// invariant below (results in stream order, errors with a kind and a
// message, the reader's buffer bounded by the limit, decode(encode(m)) == m).
// Built as fuzz_lmcp (clang, MTMR_FUZZ=ON) and as fuzz_lmcp_replay, which
// replays fuzz/corpus/lmcp (and the shared OpenAMASE capture) under CTest.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "lmcp/cmasi.h"
#include "lmcp/codec.h"
#include "lmcp/frame_reader.h"

namespace {

using namespace mtmr::lmcp;

void Fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_lmcp: %s\n%s\n", what, detail.c_str());
  std::abort();
}

// The bytes a reader may hold beyond its limit: a frame's markers, its size
// and checksum digits, and the chunk just fed.
constexpr size_t kFrameOverhead = 4 * 8 + 2 * 10;

void ReadTypedViews(const Object& o) {
  (void)As<SessionStatus>(o);
  (void)As<AirVehicleState>(o);
  (void)As<EntityState>(o);
  (void)As<MissionCommand>(o);
  (void)As<VehicleActionCommand>(o);
  (void)As<LoiterAction>(o);
  EntityConfiguration entity;
  std::string error;
  (void)FromObject(o, &entity, &error);
  AirVehicleConfiguration air;
  (void)FromObject(o, &air, &error);
}

void CheckMessage(const Message& message) {
  if (message.object.is_null()) Fail("a decoded message with a null root", "");
  const std::string problem = message.object.Validate();
  if (!problem.empty()) Fail("a decoded object that does not validate", problem);
  ReadTypedViews(message.object);
  // What was read must write back and read again to the same message.
  const std::string frame = EncodeFrame(message);
  FrameReader again("again");
  again.Feed(frame);
  ReadResult result;
  if (!again.Next(&result) || !result.ok())
    Fail("a re-encoded message does not decode", result.error.ToString());
  if (*result.message != message) Fail("decode(encode(m)) != m", frame);
  if (again.Next(&result) || again.Finish(&result)) Fail("a re-encoded frame has leftovers", frame);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 256 * 1024) return 0;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  // Chunks of 1..256 bytes, as TCP may deliver them; a limit small enough
  // that the fuzzer reaches it.
  const size_t chunk = size > 0 ? static_cast<unsigned char>(bytes[0]) + 1 : 1;
  constexpr size_t kLimit = 4096;
  FrameReader reader("fuzz", kLimit);
  uint64_t last_offset = 0;
  auto check = [&](const ReadResult& r) {
    if (r.ok() != (r.kind == ReadError::kNone)) Fail("result kind disagrees with ok()", "");
    if (!r.ok() && r.error.message.empty()) Fail("an error without a message", "");
    if (r.offset < last_offset) Fail("results out of stream order", std::to_string(r.offset));
    if (r.offset + r.size > size) Fail("a result beyond the stream", std::to_string(r.offset));
    last_offset = r.offset;
    if (r.ok()) CheckMessage(*r.message);
  };
  ReadResult result;
  for (size_t i = 0; i < size; i += chunk) {
    const std::string_view piece = bytes.substr(i, chunk);
    reader.Feed(piece);
    while (reader.Next(&result)) check(result);
    if (reader.buffered() > kLimit + kFrameOverhead + piece.size())
      Fail("the reader holds more than its limit", std::to_string(reader.buffered()));
  }
  if (reader.Finish(&result)) {
    if (result.kind != ReadError::kTruncated) Fail("Finish reported a non-truncation", "");
    check(result);
  }
  if (reader.buffered() != 0) Fail("bytes left after Finish", "");

  // The input as one bare LMCP message (what a frame body carries).
  Object root;
  bool has_checksum = false;
  std::string error;
  if (DecodeLmcpMessage(bytes, &root, &has_checksum, &error)) {
    Message message = MakeMessage(root);
    message.has_checksum = has_checksum;
    CheckMessage(message);
  } else if (error.empty()) {
    Fail("DecodeLmcpMessage failed without a message", "");
  }
  return 0;
}
