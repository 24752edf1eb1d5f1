// Regroups VideoChunk messages into frames: keyed by (frame ID, chunk index), any arrival order,
// duplicates ignored, at most `max_frames` frames in flight (the oldest is finished with what it
// has when a new one needs the room), and a deadline after which a frame is finished anyway.
// Erasure-code parity, when the sender adds it, rebuilds missing data chunks at finishing time.
// Memory is bounded: max_frames slots of at most kMaxFecSymbols x (chunk size + resync) bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "swiftlet/video/resync_index.h"
#include "swiftlet/video/video_chunk.h"

namespace swiftlet::ground {

struct ReassemblySettings {
  std::size_t max_frames = 6;         // in flight
  std::uint64_t deadline_us = 80000;  // after the frame's first chunk (two frames at 25 FPS)
  // An incomplete frame also finishes this long after a newer frame's first chunk: the sender
  // has moved on, and only reordering within a few packets can still bring its chunks.
  std::uint64_t grace_us = 6000;
};

// A frame as it left reassembly: its bytes (zeros where chunks are missing) and what arrived.
struct AssembledFrame {
  std::uint32_t frame_id = 0;
  std::uint32_t capture_us = 0;
  std::uint64_t first_arrival_us = 0;
  std::uint64_t finished_us = 0;
  std::uint16_t chunk_size = 0;
  std::uint16_t data_chunks = 0;
  std::uint8_t parity_chunks = 0;
  std::uint8_t flags = 0;
  std::uint32_t frame_length = 0;
  std::uint16_t scan_offset = 0;
  std::uint32_t header_hash = 0;
  std::vector<std::uint8_t> bytes;         // frame_length
  std::vector<std::uint8_t> present;       // per data chunk: received or rebuilt
  std::vector<video::ResyncPoint> resync;  // per data chunk (valid where present)
  std::uint16_t received_data = 0, received_parity = 0, rebuilt = 0;

  bool complete() const;
  bool has_resync() const { return (flags & video::kChunkFlagResync) != 0; }
};

enum class ChunkVerdict : std::uint8_t {
  kAccepted,
  kDuplicate,     // this (frame, chunk) already arrived
  kLate,          // its frame was already finished
  kInconsistent,  // disagrees with the frame's other chunks (length, counts, chunk size, ...)
};

struct ReassemblyStats {
  std::uint32_t chunks = 0, duplicates = 0, late = 0, inconsistent = 0;
  std::uint32_t frames_finished = 0;
  std::uint32_t frames_complete = 0;     // every data chunk (after parity)
  std::uint32_t frames_by_deadline = 0;  // finished incomplete by the deadline or the grace
  std::uint32_t frames_evicted = 0;      // finished incomplete to make room
  std::uint32_t chunks_rebuilt = 0;      // by the erasure code
  std::uint32_t frames_discarded = 0;    // finished but never taken by pop() (bounded backlog)
};

class FrameReassembler {
 public:
  explicit FrameReassembler(ReassemblySettings settings = {});

  ChunkVerdict add(const video::VideoChunkMessage& chunk, std::uint64_t now_us);
  // Takes the oldest finished frame: complete frames finish at once (with every older frame in
  // flight, since a newer frame is ready to show), incomplete ones at their deadline.
  bool pop(AssembledFrame& out, std::uint64_t now_us);
  // Finishes everything in flight (end of stream).
  void flush(std::uint64_t now_us);

  const ReassemblyStats& stats() const { return stats_; }
  std::size_t in_flight() const { return slots_.size(); }

 private:
  struct Slot {
    AssembledFrame frame;
    std::vector<std::uint8_t> symbols;  // (k + m) symbols of kResyncFieldSize + chunk_size
    std::vector<std::uint8_t> got;      // per symbol
    std::uint64_t newer_seen_us = 0;    // first chunk of a newer frame, 0 = none yet
  };
  Slot* find_or_start(const video::VideoChunkMessage& c, std::uint64_t now_us);
  void finish(Slot& s, std::uint64_t now_us);
  void store(Slot& s, const video::VideoChunkMessage& c);

  ReassemblySettings settings_;
  ReassemblyStats stats_;
  std::deque<Slot> slots_;  // in frame-ID order
  std::deque<AssembledFrame> done_;
  bool any_finished_ = false;
  std::uint32_t last_finished_id_ = 0;
};

}  // namespace swiftlet::ground
