// Everything the firmware runs, in one place, created once at boot (no heap after): the ports,
// the flight core's objects, and the wait-free exchanges between the two cores.
//
//   core 1  control task   FlightLoop (IMU -> FlightController -> motors), parameter service
//   core 0  comms task     DroneLink (commands, telemetry 50 Hz, parameters), VideoStreamer,
//                          battery, status LED, saving parameters, console commands
//           camera task    esp_camera_fb_get -> queue (esp_camera_source.h)
//           console task   serial lines -> queue
//   between  TripleBuffer<PilotCommand>, TripleBuffer<FlightTelemetry>, the parameter request
//            and reply queues, TripleBuffer<ParameterTable> (to save), SpscQueue<ConsoleLine>
#pragma once

#include "board.h"
#include "esp_battery.h"
#include "esp_camera_source.h"
#include "esp_clock.h"
#include "esp_i2c_bus.h"
#include "esp_spi_bus.h"
#include "esp_motors.h"
#include "esp_udp.h"
#include "hmac_authenticator.h"
#include "nvs_store.h"
#include "status_led.h"
#include "swiftlet/drivers/battery_monitor.h"
#include "swiftlet/drivers/icm42688.h"
#include "swiftlet/drivers/mpu6050.h"
#include "swiftlet/exchange/spsc_queue.h"
#include "swiftlet/exchange/triple_buffer.h"
#include "swiftlet/flight/flight_loop.h"
#include "swiftlet/link/drone_link.h"
#include "swiftlet/link/pairing.h"
#include "swiftlet/video/video_streamer.h"

namespace swiftlet::firmware {

struct Drone {
  Drone(const BoardConfig& b, const Mpu6050Settings& mpu_settings, const Icm42688Settings& icm_settings,
        const link::PairingKey& key, const link::DroneLinkSettings& link_settings)
      : board(b),
        mpu(i2c, clock, mpu_settings),
        icm(spi, clock, icm_settings),
        loop(b.imu_chip == ImuChip::kIcm42688 ? static_cast<hal::Imu&>(icm) : static_cast<hal::Imu&>(mpu), motors,
             clock, controller, commands, telemetry),
        mac(key),
        link(udp, mac, commands, telemetry, requests, replies, link_settings),
        streamer(camera, udp, video::VideoStreamerSettings{}) {}

  BoardConfig board;
  EspClock clock;
  EspI2cBus i2c;
  EspSpiBus spi;
  Mpu6050 mpu;    // one of the two is flown: board.imu_chip
  Icm42688 icm;
  bool imu_ok = false;
  EspMotors motors;
  FlightController controller;
  TripleBuffer<PilotCommand> commands;
  TripleBuffer<FlightTelemetry> telemetry;
  TripleBuffer<ParameterTable> parameters_to_save;
  link::ParamRequestQueue requests;
  link::ParamReplyQueue replies;
  FlightLoop loop;
  EspUdp udp;
  ports::HmacAuthenticator mac;
  link::DroneLink link;
  EspCameraSource camera;
  bool camera_ok = false;
  video::VideoStreamer streamer;
  EspBattery battery;
  bool battery_ok = false;
  BatteryMonitor battery_monitor;
  StatusLed led;
  NvsStore nvs;
  SpscQueue<link::ConsoleLine, 4> console;
};

void control_task(void* drone);  // core 1
void comms_task(void* drone);    // core 0
void console_task(void* drone);  // core 0

}  // namespace swiftlet::firmware
