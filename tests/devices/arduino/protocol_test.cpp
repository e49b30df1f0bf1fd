// The board protocol on plain bytes: CRC test vectors, frame layout, payload
// round trips, and the streaming decoder on split chunks, damage and garbage.

#include "devices/arduino/protocol.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <set>

namespace headscan::arduino {
namespace {

std::vector<std::uint8_t> bytesOf(const char* s) {
  return std::vector<std::uint8_t>(s, s + std::strlen(s));
}

TEST(Crc16, CatalogueVectors) {
  // CRC-16/CCITT-FALSE check value from the CRC catalogue, and two more
  // computed with Python's binascii.crc_hqx(data, 0xFFFF), an independent
  // implementation of the same polynomial and initial value.
  const auto check = bytesOf("123456789");
  EXPECT_EQ(crc16(check.data(), check.size()), 0x29B1);
  const auto a = bytesOf("A");
  EXPECT_EQ(crc16(a.data(), a.size()), 0xB915);
  EXPECT_EQ(crc16(nullptr, 0), 0xFFFF);
  // Continuing from a partial CRC gives the CRC of the whole.
  const std::uint16_t part = crc16(check.data(), 4);
  EXPECT_EQ(crc16(check.data() + 4, check.size() - 4, part), 0x29B1);
}

TEST(Frame, LayoutOfAHeartbeat) {
  const auto f =
      encodeFrame(static_cast<std::uint8_t>(MessageType::Heartbeat), 1, 0x01020304, nullptr, 0);
  // Sync, length 0, type 0x15, seq 1 (LE), time 0x01020304 (LE), CRC 0xDFA0
  // (binascii.crc_hqx of bytes 2..9) sent low byte first.
  const std::vector<std::uint8_t> want = {0xA5, 0x5A, 0x00, 0x15, 0x01, 0x00,
                                          0x04, 0x03, 0x02, 0x01, 0xA0, 0xDF};
  EXPECT_EQ(f, want);
}

TEST(Frame, RefusesOversizedPayload) {
  std::vector<std::uint8_t> big(kMaxPayload + 1, 0);
  EXPECT_THROW(encodeFrame(0x02, 0, 0, big.data(), big.size()), std::invalid_argument);
}

std::vector<DecodeEvent> decodeAll(const std::vector<std::uint8_t>& bytes) {
  Decoder d;
  std::vector<DecodeEvent> ev;
  d.feed(bytes.data(), bytes.size(), ev);
  return ev;
}

Frame frameOf(MessageType type, std::uint16_t seq, std::uint32_t t,
              const std::vector<std::uint8_t>& payload) {
  const auto bytes =
      encodeFrame(static_cast<std::uint8_t>(type), seq, t, payload.data(), payload.size());
  const auto ev = decodeAll(bytes);
  EXPECT_EQ(ev.size(), 1u);
  EXPECT_TRUE(!ev.empty() && ev[0].ok);
  return ev.empty() ? Frame{} : ev[0].frame;
}

TEST(Payload, RoundTrips) {
  Hello h;
  h.firmware_major = 2;
  h.firmware_minor = 7;
  std::memcpy(h.board_id.data(), "MEGA-042", 8);
  h.boot_id = 0xDEADBEEF;
  h.gyro_scale = 1.5e-4f;
  h.accel_scale = 0.038f;
  h.mag_scale = 0.0917f;
  h.track_um = 206897;
  const auto hf = frameOf(MessageType::Hello, 3, 99, encode(h));
  const auto hd = decodeHello(hf);
  ASSERT_TRUE(hd);
  EXPECT_EQ(hd->boardId(), "MEGA-042");
  EXPECT_EQ(hd->boot_id, 0xDEADBEEFu);
  EXPECT_EQ(hd->firmware_minor, 7);
  EXPECT_FLOAT_EQ(hd->gyro_scale, 1.5e-4f);
  EXPECT_EQ(hd->track_um, 206897u);
  EXPECT_EQ(hf.seq, 3);
  EXPECT_EQ(hf.t_us, 99u);

  ImuRaw imu;
  imu.gyro = {-32768, 0, 32767};
  imu.accel = {1, -2, 256};
  imu.mag = {-1000, 500, 7};
  const auto id = decodeImu(frameOf(MessageType::Imu, 0, 0, encode(imu)));
  ASSERT_TRUE(id);
  EXPECT_EQ(id->gyro, imu.gyro);
  EXPECT_EQ(id->accel, imu.accel);
  EXPECT_EQ(id->mag, imu.mag);

  OdometryRaw o{-5, 2000000000};
  const auto od = decodeOdometry(frameOf(MessageType::Odometry, 0, 0, encode(o)));
  ASSERT_TRUE(od);
  EXPECT_EQ(od->left_ticks, -5);
  EXPECT_EQ(od->right_ticks, 2000000000);

  Status s;
  s.state = BoardState::Watchdog;
  s.faults = kFaultWatchdog | kFaultImu;
  s.measured_left_crpm = -1300;
  s.rx_errors = 12;
  const auto sd = decodeStatus(frameOf(MessageType::Status, 0, 0, encode(s)));
  ASSERT_TRUE(sd);
  EXPECT_EQ(sd->state, BoardState::Watchdog);
  EXPECT_EQ(sd->faults, kFaultWatchdog | kFaultImu);
  EXPECT_EQ(sd->measured_left_crpm, -1300);
  EXPECT_EQ(sd->rx_errors, 12);

  const auto ad =
      decodeAck(frameOf(MessageType::Ack, 0, 0, encode(Ack{0x11, 513, AckResult::Refused})));
  ASSERT_TRUE(ad);
  EXPECT_EQ(ad->type, 0x11);
  EXPECT_EQ(ad->seq, 513);
  EXPECT_EQ(ad->result, AckResult::Refused);

  const auto spd = decodeSpeeds(frameOf(MessageType::Start, 0, 0, encode(Speeds{1300, -1600})));
  ASSERT_TRUE(spd);
  EXPECT_EQ(spd->left_crpm, 1300);
  EXPECT_EQ(spd->right_crpm, -1600);
}

TEST(Payload, DecodersRejectWrongTypeOrLength) {
  const auto imuFrame = frameOf(MessageType::Imu, 0, 0, encode(ImuRaw{}));
  EXPECT_FALSE(decodeOdometry(imuFrame));
  EXPECT_FALSE(decodeStatus(imuFrame));
  EXPECT_FALSE(decodeHello(imuFrame));
  const std::vector<std::uint8_t> short_imu(17, 0);
  EXPECT_FALSE(decodeImu(frameOf(MessageType::Imu, 0, 0, short_imu)));
  Status bad;
  auto b = encode(bad);
  b[0] = 9;  // no such state
  EXPECT_FALSE(decodeStatus(frameOf(MessageType::Status, 0, 0, b)));
  // A Hello of another version is recognised by its first byte whatever its length.
  const auto v2 = decodeHello(frameOf(MessageType::Hello, 0, 0, {2, 0, 0}));
  ASSERT_TRUE(v2);
  EXPECT_EQ(v2->protocol_version, 2);
  // A version-1 Hello must have the version-1 length.
  EXPECT_FALSE(decodeHello(frameOf(MessageType::Hello, 0, 0, {1, 0, 0})));
}

/// A stream of frames of mixed types and sizes.
std::vector<std::vector<std::uint8_t>> someFrames(int n, std::mt19937& rng) {
  std::vector<std::vector<std::uint8_t>> out;
  for (int i = 0; i < n; ++i) {
    std::vector<std::uint8_t> payload(rng() % (kMaxPayload + 1));
    for (auto& b : payload)
      b = static_cast<std::uint8_t>(rng());
    // Sync patterns inside payloads must not confuse the decoder.
    if (payload.size() >= 2 && i % 3 == 0) payload[0] = kSync0, payload[1] = kSync1;
    out.push_back(encodeFrame(static_cast<std::uint8_t>(1 + i % 5), static_cast<std::uint16_t>(i),
                              static_cast<std::uint32_t>(i * 10000), payload.data(),
                              payload.size()));
  }
  return out;
}

TEST(Decoder, SplitChunksGiveEveryFrameOnce) {
  std::mt19937 rng(7);
  const auto frames = someFrames(300, rng);
  std::vector<std::uint8_t> stream;
  for (const auto& f : frames)
    stream.insert(stream.end(), f.begin(), f.end());
  for (int trial = 0; trial < 20; ++trial) {
    Decoder d;
    std::vector<DecodeEvent> ev;
    std::size_t at = 0;
    while (at < stream.size()) {
      const std::size_t n =
          std::min<std::size_t>(stream.size() - at, 1 + rng() % (trial < 5 ? 3 : 200));
      d.feed(stream.data() + at, n, ev);
      at += n;
      ASSERT_LE(d.buffered(), kMaxFrameSize);
    }
    ASSERT_EQ(ev.size(), frames.size());
    for (std::size_t i = 0; i < ev.size(); ++i) {
      ASSERT_TRUE(ev[i].ok) << "event " << i << ": " << toString(ev[i].error);
      EXPECT_EQ(ev[i].frame.seq, i);
      EXPECT_EQ(encodeFrame(ev[i].frame), frames[i]);
    }
    EXPECT_EQ(d.counters().frames, frames.size());
  }
}

TEST(Decoder, EverySingleBitFlipLosesOnlyItsFrame) {
  std::mt19937 rng(11);
  const auto frames = someFrames(3, rng);
  const auto& mid = frames[1];
  for (std::size_t pos = 0; pos < mid.size(); ++pos) {
    for (int bit = 0; bit < 8; ++bit) {
      std::vector<std::uint8_t> stream = frames[0];
      std::vector<std::uint8_t> damaged = mid;
      damaged[pos] ^= static_cast<std::uint8_t>(1u << bit);
      stream.insert(stream.end(), damaged.begin(), damaged.end());
      stream.insert(stream.end(), frames[2].begin(), frames[2].end());
      // Zeros after the stream resolve a corrupted length that would make
      // the decoder wait for bytes swallowing frame 2.
      stream.insert(stream.end(), kMaxFrameSize, 0);
      const auto ev = decodeAll(stream);
      std::vector<std::uint16_t> good;
      bool error = false;
      for (const auto& e : ev) {
        if (e.ok)
          good.push_back(e.frame.seq);
        else
          error = true;
      }
      EXPECT_EQ(good, (std::vector<std::uint16_t>{0, 2})) << "byte " << pos << " bit " << bit;
      EXPECT_TRUE(error) << "byte " << pos << " bit " << bit;
    }
  }
}

TEST(Decoder, OverlongLengthIsAnErrorThenResyncs) {
  auto f = encodeFrame(0x02, 5, 0, nullptr, 0);
  std::vector<std::uint8_t> stream = {
      kSync0, kSync1, static_cast<std::uint8_t>(kMaxPayload + 1), 2, 0, 0, 0, 0, 0, 0};
  stream.insert(stream.end(), f.begin(), f.end());
  const auto ev = decodeAll(stream);
  ASSERT_GE(ev.size(), 2u);
  EXPECT_FALSE(ev[0].ok);
  EXPECT_EQ(ev[0].error, DecodeError::Length);
  EXPECT_TRUE(ev.back().ok);
  EXPECT_EQ(ev.back().frame.seq, 5);
}

TEST(Decoder, RandomGarbageNeverOverflowsAndAFrameAfterItIsFound) {
  std::mt19937 rng(3);
  Decoder d;
  std::vector<DecodeEvent> ev;
  std::vector<std::uint8_t> chunk(4096);
  std::size_t fed = 0;
  for (int round = 0; round < 256; ++round) {
    const std::size_t n = 1 + rng() % chunk.size();
    for (std::size_t i = 0; i < n; ++i) {
      // Bias towards sync bytes and small lengths so that headers occur.
      const unsigned r = rng() % 16;
      chunk[i] = r == 0   ? kSync0
                 : r == 1 ? kSync1
                 : r == 2 ? static_cast<std::uint8_t>(rng() % 70)
                          : static_cast<std::uint8_t>(rng());
    }
    d.feed(chunk.data(), n, ev);
    fed += n;
    ASSERT_LE(d.buffered(), kMaxFrameSize);
  }
  const std::size_t before = ev.size();
  std::size_t errors = 0;
  for (const auto& e : ev)
    errors += !e.ok;
  EXPECT_GT(errors, 0u);
  // Garbage that happens to carry a valid CRC is possible (1 in 65536 per
  // complete header); with ~1 MB of biased bytes there are at most a few.
  std::size_t false_frames = before - errors;
  EXPECT_LT(false_frames, 20u) << "of " << fed << " bytes";
  const auto good = encodeFrame(0x03, 4242, 77, nullptr, 0);
  std::vector<std::uint8_t> flush(kMaxFrameSize, 0);
  d.feed(good.data(), good.size(), ev);
  d.feed(flush.data(), flush.size(), ev);  // resolves a partial header swallowing it
  bool found = false;
  for (std::size_t i = before; i < ev.size(); ++i)
    found |= ev[i].ok && ev[i].frame.seq == 4242;
  EXPECT_TRUE(found);
}

TEST(Decoder, ResetForgetsAPartialFrame) {
  const auto f = encodeFrame(0x02, 9, 0, nullptr, 0);
  Decoder d;
  std::vector<DecodeEvent> ev;
  d.feed(f.data(), 5, ev);
  EXPECT_EQ(d.buffered(), 5u);
  d.reset();
  d.feed(f.data(), f.size(), ev);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_TRUE(ev[0].ok);
}

}  // namespace
}  // namespace headscan::arduino
