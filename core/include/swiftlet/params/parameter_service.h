// The drone's parameter service, split between its two sides so that the control side does no
// more than apply a change by id between two control steps:
//
//   comms side    ParameterService: takes the link's requests, resolves names, answers reads
//                 from the newest table the control side published, forwards writes by id, and
//                 builds every ParamValue answer (name, range, unit, description).
//   control side  ParameterUpdates: applies a few queued writes per tick, refusing a change of
//                 a boot-only parameter while armed, and publishes the table after a change.
//
// They share one ParameterChannel: two wait-free queues and a triple buffer. Order is kept: a
// read that follows a write is answered only once the write's result is back.
#pragma once

#include <cstdint>

#include "swiftlet/exchange/spsc_queue.h"
#include "swiftlet/exchange/triple_buffer.h"
#include "swiftlet/link/param_requests.h"
#include "swiftlet/params/parameters.h"

namespace swiftlet {

struct ParamChange {
  ParamId id = ParamId::kCount;
  float value = 0.0f;
};

struct ParamChangeResult {
  ParamId id = ParamId::kCount;
  ParamError result = ParamError::kOk;
  float stored = 0.0f, running = 0.0f;  // right after this change (ParameterTable::stored, get)
};

struct ParameterChannel {
  SpscQueue<ParamChange, 16> changes;        // comms -> control
  SpscQueue<ParamChangeResult, 16> results;  // control -> comms
  TripleBuffer<ParameterTable> published;    // control -> comms: the table after every change
};

// Control side.
class ParameterUpdates {
 public:
  explicit ParameterUpdates(ParameterChannel& channel) : channel_(channel) {}

  // Publishes the table as it is now (at start, before the comms side serves anything).
  void publish(const ParameterTable& table);
  // Applies up to `budget` queued changes, each answered (a change is taken only when its result
  // has room, so none is lost), and publishes the table if it changed. `disarmed`: boot-only
  // parameters may change (for the next start); otherwise they are refused.
  void apply(ParameterTable& table, bool disarmed, int budget = 4);

 private:
  ParameterChannel& channel_;
  std::uint32_t published_version_ = 0;
};

// Comms side.
class ParameterService {
 public:
  ParameterService(ParameterChannel& channel, link::ParamRequestQueue& requests,
                   link::ParamReplyQueue& replies)
      : channel_(channel), requests_(requests), replies_(replies) {}

  // Answers what it can without waiting; never blocks.
  void poll();

  // The newest table the control side published (valid once has_table()).
  const ParameterTable& table() const { return table_; }
  bool has_table() const { return has_table_; }
  int in_flight() const { return in_flight_; }

 private:
  // false: not now (no room, or it must wait for a write in flight); the request is held.
  bool serve(const link::ParamRequest& r);
  void answer(int index, ParamError result);
  void refresh();

  ParameterChannel& channel_;
  link::ParamRequestQueue& requests_;
  link::ParamReplyQueue& replies_;
  ParameterTable table_;
  bool has_table_ = false;
  int in_flight_ = 0;  // writes sent to the control side and not yet answered
  bool holding_ = false;
  link::ParamRequest held_;
};

// The ParamValue that describes parameter `index` of `table` (value for the next start, the
// running value, definition), with `result`.
link::ParamValueMessage describe_parameter(const ParameterTable& table, int index,
                                           ParamError result);
// The same from the values a change left.
link::ParamValueMessage describe_parameter(const ParamChangeResult& change);

}  // namespace swiftlet
