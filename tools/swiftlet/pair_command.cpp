// `swiftlet pair`: gives a real drone this ground station's link key over its serial console
// (the firmware's "key <64 hex>" line, link/pairing.h), and prints the drone's Wi-Fi name and
// WPA2 password, which both sides derive from the key.
//   swiftlet pair --port /dev/ttyACM0      # USB (Serial/JTAG or a UART adapter at 115200 8N1)
//   swiftlet pair --print                  # just the line to paste into `idf.py monitor`
#include <iostream>
#include <memory>
#include <string>

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include "commands.h"
#include "hmac_authenticator.h"
#include "key_file.h"
#include "swiftlet/link/pairing.h"

namespace swiftlet::cli {

namespace {

struct PairOptions {
  std::string port;
  std::string key;
  bool print = false;
};

std::string key_line(const ports::LinkKey& key) {
  char hex[65];
  link::key_to_hex(key, hex);
  return std::string("key ") + hex + "\n";
}

// 115200 8N1, raw, when the port is a terminal (a USB Serial/JTAG port ignores the speed).
void configure_serial(int fd) {
  termios t{};
  if (tcgetattr(fd, &t) != 0) return;  // not a terminal (a file in the tests): write as is
  cfmakeraw(&t);
  cfsetispeed(&t, B115200);
  cfsetospeed(&t, B115200);
  tcsetattr(fd, TCSANOW, &t);
}

void run_pair(const PairOptions& o) {
  ports::LinkKey key{};
  std::string error;
  if (!ports::load_key(o.key, false, key, error)) fail_with(error);
  const std::string line = key_line(key);
  const ports::HmacAuthenticator mac(key);
  char password[17];
  link::wifi_password(mac, password);
  if (!o.print && o.port.empty()) {
    fail_with(
        "pair needs --port (the drone's USB serial port, e.g. /dev/ttyACM0); --print shows the "
        "line instead");
  }
  if (o.print) {
    std::cout << line;
  } else {
    const int fd = ::open(o.port.c_str(), O_WRONLY | O_NOCTTY);
    if (fd < 0)
      fail_with("cannot open " + o.port +
                " (is the drone plugged in, and are you in the dialout group?)");
    configure_serial(fd);
    const bool ok = ::write(fd, "\n", 1) == 1 &&
                    ::write(fd, line.data(), line.size()) == static_cast<ssize_t>(line.size());
    ::close(fd);
    if (!ok) fail_with("writing to " + o.port + " failed");
    std::cerr << "swiftlet pair: key sent to " << o.port << "; the drone stores it and reboots\n";
  }
  std::cerr
      << "drone access point: swiftlet-xxxx (the last 4 hex digits of its MAC, in its boot log), "
         "WPA2 password "
      << password << "\n";
}

}  // namespace

void add_pair_command(CLI::App& app) {
  auto o = std::make_shared<PairOptions>();
  CLI::App* cmd = app.add_subcommand(
      "pair", "give a drone this ground station's link key over its serial console");
  cmd->add_option("--port", o->port, "the drone's serial port, e.g. /dev/ttyACM0");
  cmd->add_option("--key", o->key, "link key file (default ~/.config/swiftlet/link.key)");
  cmd->add_flag("--print", o->print, "print the console line instead of sending it");
  cmd->callback(guarded([o] { run_pair(*o); }));
}

}  // namespace swiftlet::cli
