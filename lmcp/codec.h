// The LMCP wire format (LMCPGuide: big-endian serialisation, null flags,
// uint16 array lengths, message header and checksum) and the TCP framing
// OpenAMASE uses around each message:
//
//   +=+=+=+= SIZE #@#@#@#@ BODY !%!%!%!% CHECKSUM ?^?^?^?^   (no spaces)
//
// where BODY = ADDRESS "$" ATTRIBUTES "$" LMCP-MESSAGE, SIZE is the byte length
// of BODY and CHECKSUM the sum of BODY's bytes modulo 2^32, both in decimal.
//
//   std::string bytes = EncodeFrame(MakeMessage(ToObject(command)));
//   // ... and back, from a stream: see frame_reader.h.
#ifndef MTMR_LMCP_CODEC_H_
#define MTMR_LMCP_CODEC_H_

#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>

#include "lmcp/object.h"

namespace mtmr {
namespace lmcp {

// The frame's attributes: content type, descriptor, source group, source
// entity id and source service id, written "lmcp|afrl.cmasi.X||0|0".  Kept as
// text so that a decoded frame re-encodes to the same bytes.
struct Attributes {
  std::string content_type = "lmcp";
  std::string descriptor;
  std::string source_group;
  std::string source_entity_id = "0";
  std::string source_service_id = "0";
};

// One framed message.
struct Message {
  std::string address;  // Usually the full type name of `object`.
  Attributes attributes;
  Object object;  // The root object, never null.
  // The LMCP message checksum is written when true, zero ("not computed")
  // otherwise; decoding records which one the sender chose.
  bool has_checksum = true;
};

// A message for `object` as OpenAMASE addresses it: address and descriptor
// "afrl.cmasi.<Type>", source group empty, entity and service id 0.
Message MakeMessage(Object object);

bool operator==(const Attributes& a, const Attributes& b);
bool operator==(const Message& a, const Message& b);
bool operator!=(const Message& a, const Message& b);
std::ostream& operator<<(std::ostream& os, const Message& message);

// The sum of the bytes, modulo 2^32 (used by both checksums).
uint32_t ByteSum(std::string_view bytes);

// Appends `object` as a struct value: the null flag, then for a non-null
// object the series name, type number, version and fields.  Asserts that the
// object is well formed (Object::Validate).
void AppendObject(const Object& object, std::string* out);
// Reads a struct value at bytes[*offset], advancing *offset.  On bad input
// returns false with *error saying what and at which byte offset (relative to
// `bytes`); *offset and *object are then unspecified.
bool ReadObject(std::string_view bytes, size_t* offset, Object* object, std::string* error);

// An LMCP message: "LMCP", uint32 size, the root object, uint32 checksum of
// everything before it (or 0).  Asserts that `root` is non-null and valid.
std::string EncodeLmcpMessage(const Object& root, bool with_checksum = true);
// The inverse; fails on a bad control string, size, object, checksum or
// trailing bytes.  *has_checksum (may be null) tells whether one was present.
bool DecodeLmcpMessage(std::string_view bytes, Object* root, bool* has_checksum,
                       std::string* error);

// ADDRESS $ ATTRIBUTES $ LMCP-MESSAGE, and the inverse.
std::string EncodeFrameBody(const Message& message);
bool DecodeFrameBody(std::string_view body, Message* message, std::string* error);

// The whole frame, markers, size and checksum included.
std::string EncodeFrame(const Message& message);

// The framing markers.
constexpr std::string_view kFrameStart = "+=+=+=+=";
constexpr std::string_view kSizeEnd = "#@#@#@#@";
constexpr std::string_view kBodyEnd = "!%!%!%!%";
constexpr std::string_view kFrameEnd = "?^?^?^?^";

}  // namespace lmcp
}  // namespace mtmr

#endif  // MTMR_LMCP_CODEC_H_
