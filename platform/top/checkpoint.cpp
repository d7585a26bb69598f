#include "top/checkpoint.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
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

bool checkpoint_written(const std::string& name, int64_t start, int64_t steps) {
  const std::string pre = "checkpoint-", suf = ".ckpt";
  if (name.size() <= pre.size() + suf.size() || name.compare(0, pre.size(), pre) != 0 ||
      name.compare(name.size() - suf.size(), suf.size(), suf) != 0)
    return false;
  const std::string digits = name.substr(pre.size(), name.size() - pre.size() - suf.size());
  if (digits.size() > 18 || digits.find_first_not_of("0123456789") != std::string::npos) return false;
  const int64_t step = std::stoll(digits);
  return checkpoint_name(step) == name && step > start && step <= steps;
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
  // In this order, each before anything after it is read (docs/robustness.md, "Checkpoints"):
  // a regular file (a FIFO or device is never opened for reading), the header, the file's
  // length against the header's, the checksum over the whole file, and only then the contents
  // (the configuration text, its bound on the payload, the state).
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw bad(std::string("cannot read the file: ") + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode))
    throw bad("not a regular file (a FIFO, device, socket or directory is never read); allowed: a checkpoint file");
  const uint64_t size = static_cast<uint64_t>(st.st_size);
  // Reads `n` bytes at `at` into `dst` (false on a short read).
  auto read_at = [&](uint64_t at, char* dst, uint64_t n) {
    while (n > 0) {
      const ssize_t got = ::pread(fd, dst, static_cast<size_t>(std::min<uint64_t>(n, 1u << 20)), static_cast<off_t>(at));
      if (got < 0 && errno == EINTR) continue;
      if (got < 0) throw bad(std::string("read error: ") + std::strerror(errno));
      if (got == 0) return false;
      dst += got;
      at += static_cast<uint64_t>(got);
      n -= static_cast<uint64_t>(got);
    }
    return true;
  };
  std::string s(kHeader, '\0');
  if (size < kHeader || !read_at(0, s.data(), kHeader) || std::memcmp(s.data(), kMagic, sizeof kMagic) != 0)
    throw bad("not a demvp checkpoint (no DEMVPCKP header)");
  const uint32_t version = get<uint32_t>(s, 8);
  if (version != kCheckpointVersion)
    throw bad("checkpoint format version " + std::to_string(version) + "; this build reads version " +
              std::to_string(kCheckpointVersion));
  const uint64_t n = get<uint64_t>(s, 16);
  if (n > size || size != n + kHeader + 8)
    throw bad("the file has " + std::to_string(size) + " bytes, the header promises " +
              (n > size ? std::to_string(n) + " and more" : std::to_string(n + kHeader + 8)) +
              (size < n + kHeader + 8 || n > size ? " (truncated)" : " (extended)"));
  {
    // The checksum over the whole file, streamed (nothing kept).
    uint64_t h = 0xcbf29ce484222325ull;
    std::string buf(1u << 20, '\0');
    for (uint64_t at = 0; at < size - 8;) {
      const uint64_t want = std::min<uint64_t>(buf.size(), size - 8 - at);
      if (!read_at(at, buf.data(), want)) throw bad("the file shrank while it was read");
      for (uint64_t i = 0; i < want; ++i) {
        h ^= static_cast<unsigned char>(buf[i]);
        h *= 0x100000001b3ull;
      }
      at += want;
    }
    char tail[8];
    if (!read_at(size - 8, tail, 8)) throw bad("the file shrank while it was read");
    uint64_t stored = 0;
    std::memcpy(&stored, tail, 8);
    if (stored != h) throw bad("checksum mismatch (the file is corrupted)");
  }
  // The payload starts with the configuration text (u64 length, bytes): its particles, steps and
  // boards bound what the rest can need.
  s.resize(kHeader + 8);
  if (n < 8 || !read_at(kHeader, s.data() + kHeader, 8)) throw bad("the payload is shorter than its own header");
  const uint64_t text_len = get<uint64_t>(s, kHeader);
  if (text_len > kMaxCheckpointConfigText || text_len > n - 8)
    throw bad("the configuration text is said to be " + std::to_string(text_len) + " bytes; allowed: at most " +
              std::to_string(std::min<uint64_t>(kMaxCheckpointConfigText, n - 8)));
  s.resize(kHeader + 8 + text_len);
  if (!read_at(kHeader + 8, s.data() + kHeader + 8, text_len)) throw bad("the file shrank while it was read");
  const Config cfg = parse_config_text(s.substr(kHeader + 8, text_len), path);
  const uint64_t limit = max_checkpoint_payload(cfg);
  if (n > limit)
    throw bad("the header promises a payload of " + std::to_string(n) + " bytes, more than the " +
              std::to_string(limit) + " its configuration can need (" + std::to_string(cfg.scenario.particles) +
              " particles, " + std::to_string(cfg.run.steps) + " steps, " + std::to_string(cfg.platform.boards) +
              " boards)");
  s.resize(kHeader + n);
  if (!read_at(kHeader + 8 + text_len, s.data() + kHeader + 8 + text_len, n - 8 - text_len))
    throw bad("the file shrank while it was read");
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
