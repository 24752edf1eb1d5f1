// The C++ side of the golden-frame test against node-mavlink (tests/golden.mjs):
//   golden_tool encode [--key PASS]   every known message, fields filled with distinct values,
//                                     one line each: NAME HEX JSON (fields by their XML names)
//   golden_tool decode [--key PASS]   frames as hex lines on stdin -> NAME JSON, or REJECT why
// With --key, frames are signed (encode) or must verify (decode) with SHA-256 of the passphrase;
// the clock is 2025-01-01 00:00 UTC (the golden runs' fixed time) plus one second per frame.
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "hex.h"
#include "sha256.h"
#include "swiftlet/mavlink/frame.h"

namespace mav = swiftlet::mavlink;

namespace {

constexpr std::uint64_t kUnixAt2025Us = 1'735'689'600ull * 1'000'000ull;

struct Fill {
  int k = 0;
  void operator()(mav::Extensions) {}
  template <class T>
  static T value(int k) {
    if constexpr (std::is_floating_point_v<T>)
      return static_cast<T>(k * 0.75 - 2.5);
    else if constexpr (std::is_same_v<T, char>)
      return static_cast<char>('a' + k % 26);
    else if constexpr (std::is_signed_v<T>)
      return static_cast<T>((k % 2 ? -1 : 1) * (k * 37 + 5) % 120);
    else
      return static_cast<T>(static_cast<std::uint64_t>(k) * 53 + 3);
  }
  template <class T>
  void operator()(const char*, T& f) {
    ++k;
    if constexpr (requires { f.size(); }) {
      for (std::size_t j = 0; j < f.size(); ++j)
        f[j] = value<typename T::value_type>(k + static_cast<int>(j));
      if constexpr (std::is_same_v<typename T::value_type, char>)
        f[f.size() / 2] = '\0';  // a shorter text
    } else {
      f = value<T>(k);
    }
  }
};

struct ToJson {
  nlohmann::json& j;
  void operator()(mav::Extensions) {}
  template <class T>
  static nlohmann::json one(T v) {
    if constexpr (std::is_same_v<T, std::uint64_t> || std::is_same_v<T, std::int64_t>)
      return std::to_string(v);
    else
      return v;
  }
  template <class T>
  void operator()(const char* name, const T& f) {
    if constexpr (requires { f.size(); }) {
      if constexpr (std::is_same_v<typename T::value_type, char>) {
        j[name] = mav::to_string(f);
      } else {
        nlohmann::json a = nlohmann::json::array();
        for (const auto& e : f) a.push_back(one(e));
        j[name] = a;
      }
    } else {
      j[name] = one(f);
    }
  }
};

std::optional<mav::Signing> signing_from(int argc, char** argv, std::uint8_t link_id) {
  for (int i = 2; i + 1 < argc; ++i) {
    if (std::string(argv[i]) == "--key") {
      const std::string p = argv[i + 1];
      mav::SigningKey k{};
      swiftlet::ports::sha256({reinterpret_cast<const std::uint8_t*>(p.data()), p.size()},
                              {nullptr, 0}, k.data());
      return mav::Signing(k, link_id, true);
    }
  }
  return std::nullopt;
}

template <class... M>
void encode_all(mav::MessageList<M...>, mav::Encoder& e) {
  std::uint64_t at = kUnixAt2025Us;
  auto one = [&](auto m) {
    using T = decltype(m);
    T::fields(m, Fill{static_cast<int>(T::kId % 7)});
    std::uint8_t out[mav::kMaxFrame];
    const std::size_t n = e.encode(m, out, at += 1'000'000);
    nlohmann::json j = nlohmann::json::object();
    T::fields(m, ToJson{j});
    std::cout << T::kName << ' ' << mav::testing::to_hex(out, n) << ' ' << j.dump() << '\n';
  };
  (one(M{}), ...);
}

template <class... M>
bool decode_one(mav::MessageList<M...>, const mav::Frame& f) {
  bool done = false;
  auto one = [&](auto tag) {
    using T = decltype(tag);
    if (done || f.msgid != T::kId) return;
    done = true;
    const T m = f.as<T>();
    nlohmann::json j = nlohmann::json::object();
    T::fields(m, ToJson{j});
    std::cout << T::kName << ' ' << j.dump() << '\n';
  };
  (one(M{}), ...);
  return done;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  auto signing = signing_from(argc, argv, 5);
  if (mode == "encode") {
    mav::Encoder e(1, 1, signing ? &*signing : nullptr);
    encode_all(mav::KnownMessages{}, e);
    return 0;
  }
  if (mode != "decode") {
    std::fprintf(stderr, "usage: golden_tool encode|decode [--key PASSPHRASE]\n");
    return 2;
  }
  mav::Parser p(signing ? &*signing : nullptr);
  std::string line;
  std::uint64_t at = kUnixAt2025Us;
  while (std::getline(std::cin, line)) {
    const std::vector<std::uint8_t> bytes = mav::testing::from_hex(line);
    const mav::ParserStats before = p.stats();
    bool any = false;
    p.parse(bytes.data(), bytes.size(), at += 1'000'000,
            [&](const mav::Frame& f) { any = decode_one(mav::KnownMessages{}, f); });
    if (!any) {
      const mav::ParserStats& a = p.stats();
      std::cout << "REJECT bad_crc=" << a.bad_crc - before.bad_crc
                << " unknown=" << a.unknown_id - before.unknown_id
                << " bad_signature=" << a.bad_signature - before.bad_signature
                << " unsigned=" << a.unsigned_refused - before.unsigned_refused << '\n';
    }
  }
  return 0;
}
