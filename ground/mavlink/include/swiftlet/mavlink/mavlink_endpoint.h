// MavlinkEndpoint: the MavlinkVehicle on a UDP socket of the ground station's event loop.
// It listens on one port (default 14555, where MAVESP8266-style bridges take a ground
// station's traffic), sends from it to the configured targets (default 127.0.0.1:14550, where
// QGroundControl and MAVProxy listen) and to whoever talks to it, and ticks the vehicle every
// 5 ms. Everything runs on the hub's thread.
#pragma once

#include <memory>

#include <boost/asio/io_context.hpp>

#include "swiftlet/mavlink/vehicle.h"

namespace swiftlet::mavlink {

struct EndpointSettings {
  hal::Endpoint listen{0x7f000001, 14555};
  VehicleSettings vehicle;
};

struct EndpointStats {
  VehicleStats vehicle;
  std::uint64_t datagrams = 0, send_errors = 0;
};

class MavlinkEndpoint {
 public:
  // Throws std::runtime_error when the port cannot be bound (the message says which).
  MavlinkEndpoint(ground::Hub& hub, boost::asio::io_context& io, EndpointSettings s);
  ~MavlinkEndpoint();
  std::uint16_t port() const;
  EndpointStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swiftlet::mavlink
