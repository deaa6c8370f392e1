#include "syncopt/report/provenance.hpp"

#include <array>
#include <cctype>
#include <cstdint>
#include <ctime>
#include <mutex>

#include "syncopt/cases/case_writer.hpp"
#include "syncopt/report/build_info.hpp"

namespace syncopt::report {
namespace {

std::mutex g_mutex;
std::string g_command_line = "syncopt";

// A word as a POSIX shell would need it to mean itself: bare when it has only safe characters.
std::string shell_word(const std::string& word) {
  bool safe = !word.empty();
  for (char ch : word)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || std::string_view("-_./=:,+@%").find(ch) != std::string_view::npos)) safe = false;
  if (safe) return word;
  std::string out = "'";
  for (char ch : word) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

constexpr std::array<std::uint32_t, 64> kRound = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5, 0xd807aa98, 0x12835b01,
    0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc,
    0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147,
    0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116, 0x1e376c08,
    0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3, 0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208,
    0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};

std::uint32_t rotr(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

} // namespace

void record_command_line(int argc, const char* const* argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) line += (i ? " " : "") + shell_word(i == 0 ? std::string("syncopt") : std::string(argv[i]));
  std::lock_guard lock(g_mutex);
  g_command_line = line;
}

std::string sha256_hex(const std::string& bytes) {
  std::array<std::uint32_t, 8> h = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  std::string m = bytes;
  const std::uint64_t bits = static_cast<std::uint64_t>(bytes.size()) * 8;
  m += static_cast<char>(0x80);
  while (m.size() % 64 != 56) m += '\0';
  for (int i = 7; i >= 0; --i) m += static_cast<char>((bits >> (8 * i)) & 0xff);
  for (std::size_t block = 0; block < m.size(); block += 64) {
    std::array<std::uint32_t, 64> w{};
    for (int i = 0; i < 16; ++i)
      for (int b = 0; b < 4; ++b) w[i] = (w[i] << 8) | static_cast<unsigned char>(m[block + 4 * i + b]);
    for (int i = 16; i < 64; ++i) {
      const std::uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
      const std::uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
      w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    auto v = h;
    for (int i = 0; i < 64; ++i) {
      const std::uint32_t s1 = rotr(v[4], 6) ^ rotr(v[4], 11) ^ rotr(v[4], 25);
      const std::uint32_t ch = (v[4] & v[5]) ^ (~v[4] & v[6]);
      const std::uint32_t t1 = v[7] + s1 + ch + kRound[i] + w[i];
      const std::uint32_t s0 = rotr(v[0], 2) ^ rotr(v[0], 13) ^ rotr(v[0], 22);
      const std::uint32_t maj = (v[0] & v[1]) ^ (v[0] & v[2]) ^ (v[1] & v[2]);
      v = {t1 + s0 + maj, v[0], v[1], v[2], v[3] + t1, v[4], v[5], v[6]};
    }
    for (int i = 0; i < 8; ++i) h[i] += v[i];
  }
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (std::uint32_t word : h)
    for (int shift = 28; shift >= 0; shift -= 4) out += digits[(word >> shift) & 0xf];
  return out;
}

Provenance provenance_of(const cases::CaseSet& set) { return provenance_of(set.gears); }

Provenance provenance_of(const std::vector<model::Case>& cases) {
  Provenance p;
  p.version = SYNCOPT_BUILD_VERSION;
  p.git_commit = SYNCOPT_BUILD_COMMIT;
  {
    std::lock_guard lock(g_mutex);
    p.command_line = g_command_line;
  }
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &utc);
  p.date_utc = date;
  nlohmann::json resolved = nlohmann::json::array();
  for (const model::Case& c : cases) resolved.push_back(cases::case_to_json(c));
  p.case_sha256 = sha256_hex(resolved.dump());
  return p;
}

nlohmann::json provenance_json(const Provenance& p) {
  return {{"syncopt_version", p.version}, {"git_commit", p.git_commit}, {"command_line", p.command_line},
          {"date_utc", p.date_utc}, {"case_sha256", p.case_sha256}};
}

nlohmann::json with_provenance(nlohmann::json json, const cases::CaseSet& set) {
  if (!set.warnings.empty()) { // values accepted but implausible: scripts see what a person sees on stderr
    nlohmann::json warnings = nlohmann::json::array();
    for (const cases::Diagnostic& w : set.warnings) warnings.push_back({{"location", w.location}, {"key", w.key}, {"message", w.message}});
    json["warnings"] = warnings;
  }
  return with_provenance(std::move(json), set.gears);
}

nlohmann::json with_provenance(nlohmann::json json, const std::vector<model::Case>& cases) {
  json["provenance"] = provenance_json(provenance_of(cases));
  return json;
}

} // namespace syncopt::report
