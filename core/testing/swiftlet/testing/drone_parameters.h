// Both halves of the drone's parameter service on one thread, for tests that stand in for a
// drone: serve() runs the comms side, the control side (disarmed unless told), and the comms side
// again, so a request queued before it is answered by the time it returns.
#pragma once

#include "swiftlet/params/parameter_service.h"

namespace swiftlet::testing {

struct DroneParameters {
  DroneParameters(link::ParamRequestQueue& requests, link::ParamReplyQueue& replies)
      : service(channel, requests, replies), updates(channel) {
    updates.publish(table);
  }
  void serve(bool disarmed = true) {
    service.poll();
    updates.apply(table, disarmed);
    service.poll();
  }

  ParameterTable table;
  ParameterChannel channel;
  ParameterService service;
  ParameterUpdates updates;
};

}  // namespace swiftlet::testing
