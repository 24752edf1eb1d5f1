// Everything the firmware runs, in one place, created once at boot (no heap after): the ports,
// the flight core's objects, and the wait-free exchanges between the two cores.
//
//   core 1  control task   ControlTask (runtime/control_task.h): FlightLoop (IMU ->
//                          FlightController -> motors), parameter changes by id
//   core 0  comms task     CommsTask (runtime/comms_task.h): DroneLink (commands, telemetry
//                          50 Hz), ParameterService, VideoStreamer, battery, status LED,
//                          saving parameters, console commands
//           camera task    esp_camera_fb_get -> queue (esp_camera_source.h)
//           console task   serial lines -> queue
//   between  TripleBuffer<PilotCommand>, TripleBuffer<FlightTelemetry>, the ParameterChannel
//            (change and result queues, the published table), ConsoleQueue
// The task bodies are the core's, so `swiftlet sim` runs them too; the files here only wait
// for the wake-up and call them.
#pragma once

#include <atomic>
#include <optional>

#include "board.h"
#include "esp_battery.h"
#include "esp_camera_source.h"
#include "esp_clock.h"
#include "esp_i2c_bus.h"
#include "esp_motors.h"
#include "esp_spi_bus.h"
#include "esp_system_port.h"
#include "esp_udp.h"
#include "hmac_authenticator.h"
#include "nvs_store.h"
#include "status_led.h"
#include "swiftlet/drivers/icm42688.h"
#include "swiftlet/drivers/mpu6050.h"
#include "swiftlet/exchange/triple_buffer.h"
#include "swiftlet/link/drone_link.h"
#include "swiftlet/link/pairing.h"
#include "swiftlet/runtime/comms_task.h"
#include "swiftlet/runtime/control_task.h"
#include "swiftlet/video/video_streamer.h"

namespace swiftlet::firmware {

struct Drone {
  Drone(const BoardConfig& b, const Mpu6050Settings& mpu_settings,
        const Icm42688Settings& icm_settings, const link::PairingKey& key,
        const link::DroneLinkSettings& link_settings)
      : board(b),
        mpu(i2c, clock, mpu_settings),
        icm(spi, clock, icm_settings),
        control(b.imu_chip == ImuChip::kIcm42688 ? static_cast<hal::Imu&>(icm)
                                                 : static_cast<hal::Imu&>(mpu),
                motors, clock, controller, commands, telemetry, parameters),
        mac(key),
        link(udp, mac, commands, telemetry, requests, replies, link_settings),
        parameter_service(parameters, requests, replies),
        streamer(camera, udp, video::VideoStreamerSettings{}) {}

  BoardConfig board;
  EspClock clock;
  EspI2cBus i2c;
  EspSpiBus spi;
  Mpu6050 mpu;  // one of the two is flown: board.imu_chip
  Icm42688 icm;
  bool imu_ok = false;
  EspMotors motors;
  FlightController controller;
  TripleBuffer<PilotCommand> commands;
  TripleBuffer<FlightTelemetry> telemetry;
  ParameterChannel parameters;
  link::ParamRequestQueue requests;
  link::ParamReplyQueue replies;
  ControlTask control;
  EspUdp udp;
  ports::HmacAuthenticator mac;
  link::DroneLink link;
  ParameterService parameter_service;
  EspCameraSource camera;
  bool camera_ok = false;
  video::VideoStreamer streamer;
  EspBattery battery;
  bool battery_ok = false;
  StatusLed led;
  NvsStore nvs;
  EspSystem system;
  ConsoleQueue console;
  std::optional<CommsTask> comms;  // built in boot() once the board's parts are probed
  // The IMU's data-ready (control_task.cpp): chosen at boot, then the ISR's 32-bit sample time,
  // its edge count, and whether an edge wakes the control task (false once on the timer).
  bool data_ready = false;
  std::atomic<std::uint32_t> data_ready_us{0};
  std::atomic<std::uint32_t> data_ready_edges{0};
  std::atomic<bool> wake_on_data_ready{false};
};

void control_task(void* drone);  // core 1
void comms_task(void* drone);    // core 0
void console_task(void* drone);  // core 0

}  // namespace swiftlet::firmware
