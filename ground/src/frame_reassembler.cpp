#include "swiftlet/ground/frame_reassembler.h"

#include <cstring>

#include "swiftlet/video/erasure_code.h"

namespace swiftlet::ground {

using video::kResyncFieldSize;
using video::VideoChunkMessage;

namespace {
// Frame IDs wrap after 2^32 frames (5.4 years at 25 FPS); compare them as a sequence space.
bool newer(std::uint32_t a, std::uint32_t b) { return static_cast<std::int32_t>(a - b) > 0; }
}  // namespace

bool AssembledFrame::complete() const {
  for (std::uint8_t p : present)
    if (!p) return false;
  return !present.empty();
}

FrameReassembler::FrameReassembler(ReassemblySettings settings) : settings_(settings) {
  if (settings_.max_frames == 0) settings_.max_frames = 1;
}

FrameReassembler::Slot* FrameReassembler::find_or_start(const VideoChunkMessage& c,
                                                        std::uint64_t now_us) {
  auto it = slots_.begin();
  for (; it != slots_.end(); ++it) {
    if (it->frame.frame_id == c.frame_id) return &*it;
    if (newer(it->frame.frame_id, c.frame_id)) break;  // insert before the first newer frame
  }
  if (slots_.size() >= settings_.max_frames) {
    // Room for this frame means finishing the oldest; an even older chunk is not worth it.
    if (it == slots_.begin()) {
      ++stats_.late;
      return nullptr;
    }
    const std::uint32_t id = c.frame_id;
    finish(slots_.front(), now_us);
    ++stats_.frames_evicted;
    slots_.pop_front();
    for (it = slots_.begin(); it != slots_.end() && !newer(it->frame.frame_id, id); ++it) {
    }
  }
  Slot s;
  AssembledFrame& f = s.frame;
  f.frame_id = c.frame_id;
  f.capture_us = c.capture_us;
  f.first_arrival_us = now_us;
  f.chunk_size = c.chunk_size;
  f.data_chunks = c.data_chunks;
  f.parity_chunks = c.parity_chunks;
  f.flags = c.flags;
  f.frame_length = c.frame_length;
  f.scan_offset = c.scan_offset;
  f.header_hash = c.header_hash;
  const std::size_t symbols = std::size_t{c.data_chunks} + c.parity_chunks;
  s.symbols.assign(symbols * (kResyncFieldSize + c.chunk_size), 0);
  s.got.assign(symbols, 0);
  return &*slots_.insert(it, std::move(s));
}

ChunkVerdict FrameReassembler::add(const VideoChunkMessage& c, std::uint64_t now_us) {
  ++stats_.chunks;
  if (any_finished_ && !newer(c.frame_id, last_finished_id_)) {
    ++stats_.late;
    return ChunkVerdict::kLate;
  }
  Slot* s = find_or_start(c, now_us);
  if (!s) return ChunkVerdict::kLate;
  for (Slot& older : slots_) {
    if (!newer(c.frame_id, older.frame.frame_id)) break;
    if (older.newer_seen_us == 0) older.newer_seen_us = now_us == 0 ? 1 : now_us;
  }
  const AssembledFrame& f = s->frame;
  if (f.data_chunks != c.data_chunks || f.parity_chunks != c.parity_chunks ||
      f.chunk_size != c.chunk_size || f.frame_length != c.frame_length || f.flags != c.flags ||
      f.scan_offset != c.scan_offset || f.header_hash != c.header_hash ||
      f.capture_us != c.capture_us) {
    ++stats_.inconsistent;
    return ChunkVerdict::kInconsistent;
  }
  if (s->got[c.chunk_index]) {
    ++stats_.duplicates;
    return ChunkVerdict::kDuplicate;
  }
  store(*s, c);
  if (s->frame.received_data + s->frame.received_parity >= s->frame.data_chunks) {
    // Decodable now: finish it and everything older (a newer picture is ready).
    const std::uint32_t id = c.frame_id;
    while (!slots_.empty() && !newer(slots_.front().frame.frame_id, id)) {
      finish(slots_.front(), now_us);
      slots_.pop_front();
    }
  }
  return ChunkVerdict::kAccepted;
}

void FrameReassembler::store(Slot& s, const VideoChunkMessage& c) {
  const std::size_t symbol = kResyncFieldSize + s.frame.chunk_size;
  std::memcpy(s.symbols.data() + std::size_t{c.chunk_index} * symbol, c.protected_block,
              c.protected_size);
  s.got[c.chunk_index] = 1;
  if (c.is_parity()) {
    ++s.frame.received_parity;
  } else {
    ++s.frame.received_data;
  }
}

void FrameReassembler::finish(Slot& s, std::uint64_t now_us) {
  AssembledFrame& f = s.frame;
  const std::size_t k = f.data_chunks, m = f.parity_chunks;
  const std::size_t symbol = kResyncFieldSize + f.chunk_size;
  if (f.received_data < k && f.received_data + f.received_parity >= k) {
    std::uint8_t* data[video::kMaxFecSymbols];
    const std::uint8_t* parity[video::kMaxParitySymbols] = {};
    bool present[video::kMaxFecSymbols];
    for (std::size_t i = 0; i < k; ++i) {
      data[i] = s.symbols.data() + i * symbol;
      present[i] = s.got[i] != 0;
    }
    for (std::size_t j = 0; j < m; ++j)
      parity[j] = s.got[k + j] ? s.symbols.data() + (k + j) * symbol : nullptr;
    if (video::erasure_recover(data, present, k, parity, m, symbol)) {
      for (std::size_t i = 0; i < k; ++i) {
        if (!s.got[i]) {
          s.got[i] = 1;
          ++f.rebuilt;
          ++stats_.chunks_rebuilt;
        }
      }
    }
  }
  f.bytes.assign(f.frame_length, 0);
  f.present.assign(k, 0);
  f.resync.assign(k, video::ResyncPoint{});
  for (std::size_t i = 0; i < k; ++i) {
    if (!s.got[i]) continue;
    const std::uint8_t* sym = s.symbols.data() + i * symbol;
    f.present[i] = 1;
    f.resync[i] = video::get_resync(sym);
    const std::size_t n =
        video::chunk_data_size(f.frame_length, f.chunk_size, static_cast<std::uint16_t>(i));
    std::memcpy(f.bytes.data() + i * f.chunk_size, sym + kResyncFieldSize, n);
  }
  f.finished_us = now_us;
  ++stats_.frames_finished;
  if (f.complete()) {
    ++stats_.frames_complete;
  }
  any_finished_ = true;
  last_finished_id_ = f.frame_id;
  if (done_.size() >= 2 * settings_.max_frames) {
    done_.pop_front();
    ++stats_.frames_discarded;
  }
  done_.push_back(std::move(f));
}

bool FrameReassembler::pop(AssembledFrame& out, std::uint64_t now_us) {
  auto due = [&](const Slot& s) {
    return now_us - s.frame.first_arrival_us >= settings_.deadline_us ||
           (s.newer_seen_us != 0 && now_us - s.newer_seen_us >= settings_.grace_us);
  };
  while (!slots_.empty() && due(slots_.front())) {
    finish(slots_.front(), now_us);
    ++stats_.frames_by_deadline;
    slots_.pop_front();
  }
  if (done_.empty()) return false;
  out = std::move(done_.front());
  done_.pop_front();
  return true;
}

void FrameReassembler::flush(std::uint64_t now_us) {
  while (!slots_.empty()) {
    finish(slots_.front(), now_us);
    slots_.pop_front();
  }
}

}  // namespace swiftlet::ground
