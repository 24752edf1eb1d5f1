#include "swiftlet/sim/sim_board.h"

#include <cstdio>

namespace swiftlet::sim {

namespace {
const char* prefix(hal::LogLevel level) {
  switch (level) {
    case hal::LogLevel::kError:
      return "error";
    case hal::LogLevel::kWarning:
      return "warning";
    case hal::LogLevel::kInfo:
      return "info";
  }
  return "?";
}
}  // namespace

SimBoard::SimBoard(LogSink log) : log_(std::move(log)) {
  if (!log_)
    log_ = [](hal::LogLevel level, const char* text) {
      std::fprintf(stderr, "drone %s: %s\n", prefix(level), text);
    };
}

void SimBoard::refresh() { readings_.read(latest_); }

bool SimBoard::read_mv(float& pin_mv) {
  refresh();
  pin_mv = latest_.battery_v * 1000.0f;
  return true;
}

bool SimBoard::read_m(float& height_m) {
  refresh();
  height_m = latest_.height_m;
  return true;
}

void SimBoard::reboot() {
  log_(hal::LogLevel::kWarning,
       "reboot requested: the simulator keeps running (restart `swiftlet sim`)");
}

}  // namespace swiftlet::sim
