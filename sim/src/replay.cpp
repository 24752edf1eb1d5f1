#include "swiftlet/sim/replay.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace swiftlet::sim {

namespace {
[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& what) {
  throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
}
}  // namespace

std::vector<MotorSample> load_motor_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open motor log");
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line[0] != '#') break;
  }
  if (line.rfind("t,m1,m2,m3,m4", 0) != 0) fail(path, n, "header must be t,m1,m2,m3,m4");
  std::vector<MotorSample> out;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string f;
    double v[5];
    int count = 0;
    while (std::getline(fields, f, ',') && count < 6) {
      if (count == 5) fail(path, n, "more than five fields");
      errno = 0;
      char* end = nullptr;
      v[count] = std::strtod(f.c_str(), &end);
      if (f.empty() || end == f.c_str() || errno == ERANGE || !std::isfinite(v[count])) {
        fail(path, n, "not a finite number: '" + f + "'");
      }
      ++count;
    }
    if (count != 5) fail(path, n, "expected 5 fields, found " + std::to_string(count));
    MotorSample s;
    s.t = v[0];
    for (std::size_t m = 0; m < 4; ++m) {
      if (v[m + 1] < 0.0 || v[m + 1] > 1.0) fail(path, n, "motor command outside [0, 1]");
      s.command.command[m] = static_cast<float>(v[m + 1]);
    }
    if (!out.empty() && !(s.t > out.back().t)) fail(path, n, "time does not increase");
    out.push_back(s);
  }
  if (out.empty()) throw std::runtime_error(path + ": no samples");
  return out;
}

std::size_t replay(const Vehicle& vehicle, const std::vector<MotorSample>& commands,
                   float physics_hz, const BodyState& initial, std::ostream& out) {
  QuadModel model(vehicle, 1.0f / physics_hz);
  model.set_state(initial);
  out << "t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,p,q,r,w1,w2,w3,w4\n";
  const double dt = 1.0 / static_cast<double>(physics_hz);
  double t = commands.front().t;
  std::size_t rows = 0;
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const double until = i + 1 < commands.size() ? commands[i + 1].t : commands[i].t;
    const BodyState& s = model.state();
    const auto& w = model.rotor_speed();
    out << commands[i].t << ',' << s.position.x << ',' << s.position.y << ',' << s.position.z << ','
        << s.velocity.x << ',' << s.velocity.y << ',' << s.velocity.z << ',' << s.attitude.w << ','
        << s.attitude.x << ',' << s.attitude.y << ',' << s.attitude.z << ',' << s.rate.x << ','
        << s.rate.y << ',' << s.rate.z << ',' << w[0] << ',' << w[1] << ',' << w[2] << ',' << w[3]
        << '\n';
    ++rows;
    while (t + 0.5 * dt < until) {  // zero-order hold of this command
      model.step(commands[i].command);
      t += dt;
    }
  }
  return rows;
}

}  // namespace swiftlet::sim
