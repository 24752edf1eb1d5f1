#include "broad_trial.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace swiftlet::ahrs {

namespace {

constexpr std::array<const char*, 15> kColumns = {
    "t", "gx", "gy", "gz", "ax", "ay", "az", "mx", "my", "mz", "qw", "qx", "qy", "qz", "movement"};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) {
    while (!field.empty() && (field.back() == '\r' || field.back() == ' ')) field.pop_back();
    while (!field.empty() && field.front() == ' ') field.erase(field.begin());
    fields.push_back(field);
  }
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

// strtod accepts "nan"; anything else unparsable is an error.
bool parse_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno != ERANGE;
}

double rate_from_comment(const std::string& comment) {
  const std::string key = "sampling_rate_hz=";
  const std::size_t at = comment.find(key);
  if (at == std::string::npos) return 0.0;
  return std::strtod(comment.c_str() + at + key.size(), nullptr);
}

std::string base_name(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = name.rfind(".csv");
  return dot == std::string::npos ? name : name.substr(0, dot);
}

Vec3 vec(const double* v) {
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

}  // namespace

LoadResult load_broad_csv(const std::string& path) {
  LoadResult r;
  std::ifstream in(path);
  if (!in) {
    r.error = path + ": cannot open";
    return r;
  }
  r.trial.name = base_name(path);
  std::string line;
  std::size_t line_no = 0;
  double comment_rate = 0.0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line[0] == '#') {
      if (comment_rate == 0.0) comment_rate = rate_from_comment(line);
      continue;
    }
    header = split(line);
    break;
  }
  if (header.empty()) {
    r.error = path + ": no header line";
    return r;
  }
  std::array<std::size_t, kColumns.size()> index{};
  for (std::size_t c = 0; c < kColumns.size(); ++c) {
    const auto it = std::find(header.begin(), header.end(), kColumns[c]);
    if (it == header.end()) {
      r.error = path + ":" + std::to_string(line_no) + ": header lacks column '" + kColumns[c] +
                "' (expected t,gx,gy,gz,ax,ay,az,mx,my,mz,qw,qx,qy,qz,movement)";
      return r;
    }
    index[c] = static_cast<std::size_t>(it - header.begin());
  }

  double v[kColumns.size()];
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r" || line[0] == '#') continue;
    const std::vector<std::string> fields = split(line);
    if (fields.size() != header.size()) {
      r.error = path + ":" + std::to_string(line_no) + ": " + std::to_string(fields.size()) +
                " fields, header has " + std::to_string(header.size());
      return r;
    }
    for (std::size_t c = 0; c < kColumns.size(); ++c) {
      if (!parse_number(fields[index[c]], v[c])) {
        r.error = path + ":" + std::to_string(line_no) + ": column '" + kColumns[c] +
                  "': not a number: '" + fields[index[c]] + "'";
        return r;
      }
    }
    BroadSample s;
    s.t = v[0];
    if (!std::isfinite(s.t)) {
      r.error = path + ":" + std::to_string(line_no) + ": time 't' is not finite";
      return r;
    }
    s.gyro = vec(v + 1);
    s.accel = vec(v + 4);
    s.mag = vec(v + 7);
    s.imu_valid = std::all_of(v + 1, v + 10, [](double x) { return std::isfinite(x); });
    if (!s.imu_valid) ++r.trial.invalid_imu_rows;
    s.reference_valid = std::all_of(v + 10, v + 14, [](double x) { return std::isfinite(x); });
    if (s.reference_valid) s.reference = {v[10], v[11], v[12], v[13]};
    s.movement = v[14] == 1.0;
    r.trial.samples.push_back(s);
  }
  if (r.trial.samples.size() < 2) {
    r.error = path + ": fewer than two samples";
    return r;
  }
  r.trial.sample_rate_hz = comment_rate;
  if (!(comment_rate > 0.0)) {
    std::vector<double> dts;
    for (std::size_t i = 1; i < r.trial.samples.size(); ++i) {
      dts.push_back(r.trial.samples[i].t - r.trial.samples[i - 1].t);
    }
    std::nth_element(dts.begin(), dts.begin() + static_cast<std::ptrdiff_t>(dts.size() / 2),
                     dts.end());
    const double median = dts[dts.size() / 2];
    if (!(median > 0.0)) {
      r.error = path + ": no sampling rate in the comment and 't' does not increase";
      return r;
    }
    r.trial.sample_rate_hz = 1.0 / median;
  }
  r.ok = true;
  return r;
}

}  // namespace swiftlet::ahrs
