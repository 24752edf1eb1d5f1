#include "swiftlet/mavlink/frame.h"

#include <cstring>

#include "sha256.h"

namespace swiftlet::mavlink {

namespace {

constexpr std::uint64_t kUnixAt2015Us = 1'420'070'400ull * 1'000'000ull;

std::uint64_t read_le48(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 5; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

std::uint16_t frame_crc(const std::uint8_t* frame, std::size_t header_and_payload,
                        std::uint8_t crc_extra) {
  Crc16 crc;
  crc.add(frame + 1, header_and_payload - 1);
  crc.add(crc_extra);
  return crc.value();
}

}  // namespace

std::uint64_t signing_timestamp(std::uint64_t unix_us) {
  return unix_us > kUnixAt2015Us ? (unix_us - kUnixAt2015Us) / 10 : 0;
}

std::uint64_t Signing::next_timestamp(std::uint64_t unix_us) {
  const std::uint64_t now = signing_timestamp(unix_us);
  timestamp_ = now > timestamp_ ? now : timestamp_ + 1;
  return timestamp_;
}

void Signing::sign(const std::uint8_t* frame, std::size_t size, std::uint8_t out[6]) const {
  std::uint8_t digest[32];
  ports::sha256({key_.data(), key_.size()}, {frame, size}, digest);
  std::memcpy(out, digest, 6);
}

Signing::Check Signing::accept(const std::uint8_t* frame, std::size_t size, std::uint8_t sysid,
                               std::uint8_t compid, std::uint64_t unix_us) {
  const std::uint8_t* sig = frame + size - kSignatureSize;
  std::uint8_t expected[6];
  sign(frame, size - 6, expected);
  // Not constant-time: a timing side channel over UDP on a 6-byte truncated hash is no weaker
  // than guessing it, and the frame is dropped either way.
  if (std::memcmp(expected, sig + 7, 6) != 0) return Check::kBadSignature;
  const std::uint8_t link = sig[0];
  const std::uint64_t ts = read_le48(sig + 1);
  Stream* stream = nullptr;
  Stream* oldest = &streams_[0];
  for (Stream& s : streams_) {
    if (s.used && s.sysid == sysid && s.compid == compid && s.link_id == link) stream = &s;
    if (!s.used || (oldest->used && s.heard < oldest->heard)) oldest = &s;
  }
  if (stream != nullptr) {
    if (ts <= stream->timestamp) return Check::kReplayed;
  } else {
    const std::uint64_t now =
        signing_timestamp(unix_us) > timestamp_ ? signing_timestamp(unix_us) : timestamp_;
    if (ts + kNewStreamWindow < now) return Check::kTooOld;
    stream = oldest;
    *stream = Stream{sysid, compid, link, true, 0, 0};
  }
  stream->timestamp = ts;
  stream->heard = ++heard_;
  if (ts > timestamp_) timestamp_ = ts;  // a good signature moves our clock on
  return Check::kOk;
}

std::size_t Parser::next(const std::uint8_t* data, std::size_t size, std::uint64_t unix_us,
                         bool boundary) {
  has_frame_ = false;
  whole_ = false;
  if (data[0] == kMagicV1 && boundary) {
    // MAVLink 1: 6-byte header, payload, CRC. Refused; skipped whole when it fits.
    ++stats_.mavlink1;
    const std::size_t whole = size >= 2 ? 8u + data[1] : size;
    whole_ = whole <= size;
    return whole <= size ? whole : size;
  }
  if (data[0] != kMagicV2) {
    std::size_t skip = 1;
    while (skip < size && data[skip] != kMagicV2) ++skip;
    stats_.garbage_bytes += skip;
    return skip;
  }
  if (size < kHeaderSize + kChecksumSize) {
    ++stats_.truncated;
    return size;
  }
  const std::uint8_t len = data[1];
  const std::uint8_t incompat = data[2];
  if ((incompat & ~kIncompatSigned) != 0) {
    ++stats_.bad_flags;
    return 1;  // resynchronise: this may not be a frame at all
  }
  const bool is_signed = (incompat & kIncompatSigned) != 0;
  const std::size_t whole = kHeaderSize + len + kChecksumSize + (is_signed ? kSignatureSize : 0);
  if (whole > size) {
    ++stats_.truncated;
    return 1;
  }
  const std::uint32_t msgid = data[7] | (static_cast<std::uint32_t>(data[8]) << 8) |
                              (static_cast<std::uint32_t>(data[9]) << 16);
  const MessageInfo* info = find_message(msgid);
  if (info == nullptr) {
    ++stats_.unknown_id;
    whole_ = true;
    return whole;  // a frame of a dialect we do not speak: skipped whole, unchecked
  }
  const std::uint16_t crc =
      static_cast<std::uint16_t>(data[kHeaderSize + len] | (data[kHeaderSize + len + 1] << 8));
  if (frame_crc(data, kHeaderSize + len, info->crc_extra) != crc) {
    ++stats_.bad_crc;
    return 1;
  }
  if (is_signed && signing_ != nullptr) {
    switch (signing_->accept(data, whole, data[5], data[6], unix_us)) {
      case Signing::Check::kOk:
        break;
      case Signing::Check::kBadSignature:
        ++stats_.bad_signature;
        whole_ = true;
        return whole;
      case Signing::Check::kReplayed:
        ++stats_.replayed;
        whole_ = true;
        return whole;
      case Signing::Check::kTooOld:
        ++stats_.too_old;
        whole_ = true;
        return whole;
    }
    ++stats_.signed_frames;
  } else if (!is_signed && signing_ != nullptr && signing_->signed_only()) {
    ++stats_.unsigned_refused;
    whole_ = true;
    return whole;
  }
  frame_.seq = data[4];
  frame_.sysid = data[5];
  frame_.compid = data[6];
  frame_.msgid = msgid;
  // A payload longer than we know (a newer definition's extensions) is read up to what we know.
  frame_.payload_length = len < info->full_length ? len : info->full_length;
  frame_.payload.fill(0);
  std::memcpy(frame_.payload.data(), data + kHeaderSize, frame_.payload_length);
  frame_.is_signed = is_signed;
  frame_.link_id = is_signed ? data[whole - kSignatureSize] : 0;
  frame_.timestamp = is_signed ? read_le48(data + whole - kSignatureSize + 1) : 0;
  ++stats_.frames;
  has_frame_ = true;
  return whole;
}

std::size_t Encoder::frame(std::uint32_t msgid, std::uint8_t crc_extra, const std::uint8_t* payload,
                           std::size_t size, std::uint8_t (&out)[kMaxFrame],
                           std::uint64_t unix_us) {
  while (size > 1 && payload[size - 1] == 0) --size;  // MAVLink 2 trims, never the first byte
  out[0] = kMagicV2;
  out[1] = static_cast<std::uint8_t>(size);
  out[2] = signing_ != nullptr ? kIncompatSigned : 0;
  out[3] = 0;
  out[4] = seq_++;
  out[5] = sysid_;
  out[6] = compid_;
  out[7] = static_cast<std::uint8_t>(msgid);
  out[8] = static_cast<std::uint8_t>(msgid >> 8);
  out[9] = static_cast<std::uint8_t>(msgid >> 16);
  std::memcpy(out + kHeaderSize, payload, size);
  const std::uint16_t crc = frame_crc(out, kHeaderSize + size, crc_extra);
  out[kHeaderSize + size] = static_cast<std::uint8_t>(crc);
  out[kHeaderSize + size + 1] = static_cast<std::uint8_t>(crc >> 8);
  std::size_t n = kHeaderSize + size + kChecksumSize;
  if (signing_ != nullptr) {
    out[n++] = signing_->link_id();
    const std::uint64_t ts = signing_->next_timestamp(unix_us);
    for (int i = 0; i < 6; ++i) out[n++] = static_cast<std::uint8_t>(ts >> (8 * i));
    signing_->sign(out, n, out + n);
    n += 6;
  }
  return n;
}

}  // namespace swiftlet::mavlink
