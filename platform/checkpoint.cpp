#include "checkpoint.hpp"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

#include "modules/archive_sc.hpp"

namespace demvp {

namespace {

constexpr char kMagic[8] = {'D', 'E', 'M', 'V', 'P', 'C', 'K', 'P'};
constexpr size_t kHeader = 8 + 4 + 4 + 8;

uint64_t fnv1a(const char* p, size_t n) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(p[i]);
    h *= 0x100000001b3ull;
  }
  return h;
}

template <class T>
void put(std::string& s, T v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
T get(const std::string& s, size_t at) {
  T v;
  std::memcpy(&v, s.data() + at, sizeof v);
  return v;
}

}  // namespace

std::string checkpoint_name(int64_t step) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "checkpoint-%09lld.ckpt", static_cast<long long>(step));
  return buf;
}

std::string make_checkpoint(PlatformTop& top, const Config& cfg, int64_t step) {
  Archive state = Archive::saving();
  top.checkpoint(state);
  Checkpoint c;
  c.config_text = print_config(cfg);
  c.config_source = cfg.source;
  c.step = step;
  c.time_raw = sc_core::sc_time_stamp().value();
  c.resolution_s = sc_core::sc_get_time_resolution().to_seconds();
  Archive payload = Archive::saving();
  std::string st = state.data();
  payload & c.config_text & c.config_source & c.step & c.time_raw & c.resolution_s & st;
  std::string out(kMagic, sizeof kMagic);
  put<uint32_t>(out, kCheckpointVersion);
  put<uint32_t>(out, 0);
  put<uint64_t>(out, payload.data().size());
  out += payload.data();
  put<uint64_t>(out, fnv1a(out.data(), out.size()));
  return out;
}

Checkpoint read_checkpoint(const std::string& path) {
  auto bad = [&](const std::string& why) -> ConfigError {
    return ConfigError("--restart '" + path + "': " + why + "; nothing was run");
  };
  std::ifstream in(path, std::ios::binary);
  if (!in) throw bad("cannot read the file");
  const std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw bad("read error");
  if (s.size() < kHeader + 8 || std::memcmp(s.data(), kMagic, sizeof kMagic) != 0)
    throw bad("not a demvp checkpoint (no DEMVPCKP header)");
  const uint32_t version = get<uint32_t>(s, 8);
  if (version != kCheckpointVersion)
    throw bad("checkpoint format version " + std::to_string(version) + "; this build reads version " +
              std::to_string(kCheckpointVersion));
  const uint64_t n = get<uint64_t>(s, 16);
  if (n != s.size() - kHeader - 8)
    throw bad("the file has " + std::to_string(s.size()) + " bytes, the header promises " +
              std::to_string(n + kHeader + 8) + " (truncated or extended)");
  if (get<uint64_t>(s, s.size() - 8) != fnv1a(s.data(), s.size() - 8))
    throw bad("checksum mismatch (the file is corrupted)");
  Checkpoint c;
  try {
    Archive payload = Archive::loading(s.substr(kHeader, n));
    payload & c.config_text & c.config_source & c.step & c.time_raw & c.resolution_s & c.state;
    if (!payload.at_end()) throw ArchiveError("trailing bytes after the state");
  } catch (const ArchiveError& e) {
    throw bad(e.what());
  }
  if (c.step < 0) throw bad("negative step count " + std::to_string(c.step));
  return c;
}

void restore_checkpoint(PlatformTop& top, const Checkpoint& c, const std::string& path) {
  const double res = sc_core::sc_get_time_resolution().to_seconds();
  if (c.resolution_s != res)
    throw ConfigError("--restart '" + path + "': taken with a time resolution of " +
                      std::to_string(c.resolution_s) + " s, this build uses " + std::to_string(res) + " s");
  try {
    Archive ar = Archive::loading(c.state);
    top.checkpoint(ar);
    if (!ar.at_end()) throw ArchiveError("trailing bytes after the state");
  } catch (const ArchiveError& e) {
    throw ConfigError("--restart '" + path + "': " + e.what() + "; nothing was run");
  }
  top.host().resume_at(c.step, sc_core::sc_time::from_value(c.time_raw));
}

}  // namespace demvp
