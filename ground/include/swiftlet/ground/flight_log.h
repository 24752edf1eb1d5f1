// The flight log: one CSV format for every recorder -- the page's Record button and
// `swiftlet link fly --record` / `swiftlet link record` -- so one script (or PlotJuggler's CSV
// loader) reads them all. Spec: docs/flight-log.md.
//
// One row per telemetry snapshot the drone sent (50 rows/s at 50 Hz); the first column is the
// recording's own time, from 0 at its start, which each recorder writes; the rest come from
// flight_log_fields(). A value the drone does not have (no height sensor, no command yet) is an
// empty cell, never a placeholder number.
#pragma once

#include <string>

#include "swiftlet/link/messages.h"

namespace swiftlet::ground {

// "time_s,tick,state,...": the header line, without a newline.
const std::string& flight_log_header();
// Every column after time_s for one snapshot, comma-separated, without a newline.
std::string flight_log_fields(const link::TelemetryMessage& t);
// time_s (3 decimals) and the fields: one complete row, without a newline.
std::string flight_log_row(double time_s, const link::TelemetryMessage& t);

}  // namespace swiftlet::ground
