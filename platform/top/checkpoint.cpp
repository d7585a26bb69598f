#include "top/checkpoint.hpp"

#include <algorithm>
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

uint64_t max_checkpoint_payload(const Config& cfg) {
  return kMaxCheckpointConfigText + (1ull << 20) +
         static_cast<uint64_t>(cfg.scenario.particles) * kCheckpointBytesPerParticle +
         static_cast<uint64_t>(cfg.run.steps) * kCheckpointBytesPerStep +
         static_cast<uint64_t>(cfg.platform.boards) * kCheckpointBytesPerBoard;
}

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
  // Read no more than the header promises, and the header may promise no more than the largest
  // checkpoint a configuration can need: an endless or huge file (/dev/zero, a FIFO) is refused
  // after its first bytes.
  std::ifstream in(path, std::ios::binary);
  if (!in) throw bad("cannot read the file");
  std::string s(kHeader, '\0');
  in.read(s.data(), static_cast<std::streamsize>(kHeader));
  if (in.bad()) throw bad("read error");
  const bool short_header = static_cast<size_t>(in.gcount()) < kHeader;
  s.resize(static_cast<size_t>(in.gcount()));
  if (short_header || std::memcmp(s.data(), kMagic, sizeof kMagic) != 0)
    throw bad("not a demvp checkpoint (no DEMVPCKP header)");
  const uint32_t version = get<uint32_t>(s, 8);
  if (version != kCheckpointVersion)
    throw bad("checkpoint format version " + std::to_string(version) + "; this build reads version " +
              std::to_string(kCheckpointVersion));
  const uint64_t n = get<uint64_t>(s, 16);
  // Reads up to `want` more bytes; false at the end of the file.
  auto more = [&](uint64_t want) {
    char buf[1 << 16];
    while (want > 0) {
      in.read(buf, static_cast<std::streamsize>(std::min<uint64_t>(want, sizeof buf)));
      if (in.bad()) throw bad("read error");
      const auto got = static_cast<uint64_t>(in.gcount());
      if (got == 0) return false;
      s.append(buf, got);
      want -= got;
    }
    return true;
  };
  auto truncated = [&] {
    return bad("the file has " + std::to_string(s.size()) + " bytes, the header promises " +
               std::to_string(n + kHeader + 8) + " (truncated)");
  };
  // The payload starts with the configuration text (u64 length, bytes): its particles, steps and
  // boards bound what the rest can need.
  if (n < 8 || !more(8)) throw truncated();
  const uint64_t text_len = get<uint64_t>(s, kHeader);
  if (text_len > kMaxCheckpointConfigText || text_len > n - 8)
    throw bad("the configuration text is said to be " + std::to_string(text_len) + " bytes; allowed: at most " +
              std::to_string(std::min<uint64_t>(kMaxCheckpointConfigText, n - 8)));
  if (!more(text_len)) throw truncated();
  const Config cfg = parse_config_text(s.substr(kHeader + 8, text_len), path);
  const uint64_t limit = max_checkpoint_payload(cfg);
  if (n > limit)
    throw bad("the header promises a payload of " + std::to_string(n) + " bytes, more than the " +
              std::to_string(limit) + " its configuration can need (" + std::to_string(cfg.scenario.particles) +
              " particles, " + std::to_string(cfg.run.steps) + " steps, " + std::to_string(cfg.platform.boards) +
              " boards)");
  if (!more(n + 8 - 8 - text_len)) throw truncated();
  if (in.peek() != std::char_traits<char>::eof())
    throw bad("the file is longer than the " + std::to_string(n + kHeader + 8) +
              " bytes its header promises (extended)");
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
