// libFuzzer harness: the Arduino protocol decoder (devices/arduino/protocol.h)
// on an arbitrary byte stream. The first input byte picks how the stream is
// cut into chunks (0: whole; otherwise chunk sizes cycling from a seed), since
// a serial port hands the host bytes in pieces of any size. Checked: the
// decoder holds less than one whole frame; every frame it accepts is within
// the limits and re-encodes to a frame that a fresh decoder reads back
// identically; the payload decoders never accept a payload of the wrong
// type; the counters agree with the events.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "devices/arduino/protocol.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

using namespace headscan;
using namespace headscan::arduino;

bool sameFrame(const Frame& a, const Frame& b) {
  return a.type == b.type && a.seq == b.seq && a.t_us == b.t_us && a.length == b.length &&
         std::memcmp(a.payload.data(), b.payload.data(), a.length) == 0;
}

void checkFrame(const Frame& f) {
  fuzz::require(f.length <= kMaxPayload, "accepted frame longer than kMaxPayload");
  const std::vector<std::uint8_t> bytes = encodeFrame(f);
  fuzz::require(bytes.size() == kHeaderSize + f.length + kCrcSize, "encoded frame size");
  Decoder again;
  std::vector<DecodeEvent> ev;
  again.feed(bytes.data(), bytes.size(), ev);
  fuzz::require(ev.size() == 1 && ev[0].ok && sameFrame(ev[0].frame, f),
                "a decoded frame does not survive encode and decode");
  // Each payload decoder accepts only its own type.
  const auto t = static_cast<MessageType>(f.type);
  if (decodeHello(f)) fuzz::require(t == MessageType::Hello, "Hello decoded from another type");
  if (decodeImu(f)) fuzz::require(t == MessageType::Imu, "Imu decoded from another type");
  if (decodeOdometry(f))
    fuzz::require(t == MessageType::Odometry, "Odometry decoded from another type");
  if (decodeStatus(f)) fuzz::require(t == MessageType::Status, "Status decoded from another type");
  if (decodeAck(f)) fuzz::require(t == MessageType::Ack, "Ack decoded from another type");
  if (decodeSpeeds(f))
    fuzz::require(t == MessageType::Start || t == MessageType::SetSpeeds,
                  "Speeds decoded from another type");
  if (decodeHelloRequest(f))
    fuzz::require(t == MessageType::HelloRequest, "HelloRequest decoded from another type");
  if (const auto h = decodeHello(f)) (void)h->boardId();
  (void)messageName(f.type);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t mode = data[0];
  ++data;
  --size;
  Decoder d;
  std::vector<DecodeEvent> events;
  std::uint32_t state = mode;
  std::size_t pos = 0;
  while (pos < size) {
    std::size_t n = size - pos;
    if (mode != 0) {
      state = state * 1103515245u + 12345u;  // the chunk sizes: any, reproducibly
      n = std::min<std::size_t>(n, 1 + (state >> 16) % 97);
    }
    // A copy of exactly the chunk, so ASan sees any read past what was given.
    const std::vector<std::uint8_t> chunk(data + pos, data + pos + n);
    d.feed(chunk.data(), chunk.size(), events);
    // It keeps less than one whole frame: a whole one is decoded or dropped.
    fuzz::require(d.buffered() < kMaxFrameSize, "decoder holds a whole frame undecoded");
    pos += n;
    if (mode == 0xFF && pos >= size / 2 && pos - n < size / 2) d.reset();  // a reconnect
  }
  std::uint64_t ok = 0, crc = 0, length = 0;
  for (const DecodeEvent& e : events) {
    if (e.ok) {
      ++ok;
      checkFrame(e.frame);
    } else if (e.error == DecodeError::Crc) {
      ++crc;
    } else if (e.error == DecodeError::Length) {
      ++length;
    }
    (void)toString(e.error);
  }
  fuzz::require(d.counters().frames == ok, "frame counter disagrees with the events");
  fuzz::require(d.counters().crc_errors == crc, "CRC counter disagrees with the events");
  fuzz::require(d.counters().length_errors == length, "length counter disagrees with the events");
  return 0;
}
