#include "explore/explore_sweep.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "explore/explore_wordlength.hpp"
#include "io/numbers.hpp"
#include "io/output_set.hpp"
#include "outputs/json.hpp"
#include "resources/resources.hpp"

extern char** environ;

namespace demvp::explore {

namespace {

// POSIX cksum (IEEE 802.3 CRC-32, most significant bit first, over the data and its length),
// the same figure as the cksum utility prints.
uint32_t posix_cksum(const std::string& data) {
  static const auto table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i << 24;
      for (int k = 0; k < 8; ++k) c = (c & 0x80000000u) ? (c << 1) ^ 0x04C11DB7u : c << 1;
      t[i] = c;
    }
    return t;
  }();
  uint32_t crc = 0;
  auto add = [&](unsigned char b) { crc = (crc << 8) ^ table[((crc >> 24) ^ b) & 0xff]; };
  for (const char ch : data) add(static_cast<unsigned char>(ch));
  for (uint64_t n = data.size(); n; n >>= 8) add(static_cast<unsigned char>(n & 0xff));
  return ~crc;
}

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

bool parse_int(const std::string& s, long long& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtoll(s.c_str(), &end, 10);
  return errno == 0 && *end == '\0';
}

std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) return "";
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Written atomically by the output layer (software/io/output_set.hpp): a reader never sees half
// of it, and an error names the file.
void write_text(const fs::path& p, const std::string& text) { demvp::io::write_file_atomic(p.string(), text); }

std::string args_text(const std::vector<std::string>& argv) {
  std::string t;
  for (const std::string& a : argv) t += a + "\n";
  return t;
}

// A swept value as JSON: a number when it reads as one, else a string.
Json typed(const std::string& v) {
  long long i = 0;
  if (parse_int(v, i)) return Json(static_cast<int64_t>(i));
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (!v.empty() && *end == '\0') return Json(d);
  return Json(v);
}

}  // namespace

std::vector<std::string> parse_spec(const std::string& spec) {
  const std::string s = trim(spec);
  if (s.empty()) throw std::invalid_argument("empty sweep specification");
  std::vector<std::string> out;
  const size_t dots = s.find("..");
  if (dots != std::string::npos && s.find(',') == std::string::npos) {
    std::string a = s.substr(0, dots), rest = s.substr(dots + 2), st = "1";
    const size_t colon = rest.find(':');
    if (colon != std::string::npos) {
      st = rest.substr(colon + 1);
      rest = rest.substr(0, colon);
    }
    long long lo = 0, hi = 0, step = 0;
    if (!parse_int(trim(a), lo) || !parse_int(trim(rest), hi) || !parse_int(trim(st), step))
      throw std::invalid_argument("range '" + s + "' must be a..b or a..b:step with 64-bit integers");
    if (step <= 0) throw std::invalid_argument("range '" + s + "': step must be positive");
    if (hi < lo) throw std::invalid_argument("range '" + s + "': end below start");
    // In unsigned arithmetic: hi - lo and lo + i * step cannot overflow at the int64 edges.
    const unsigned long long span = static_cast<unsigned long long>(hi) - static_cast<unsigned long long>(lo);
    const unsigned long long ustep = static_cast<unsigned long long>(step);
    if (span / ustep >= kMaxSweepPoints)
      throw std::invalid_argument("range '" + s + "' has " +
                                  (span / ustep == ~0ull ? std::string("2^64") : std::to_string(span / ustep + 1)) +
                                  " values; allowed: at most " + std::to_string(kMaxSweepPoints));
    const unsigned long long count = span / ustep + 1;
    for (unsigned long long i = 0; i < count; ++i)
      out.push_back(std::to_string(static_cast<long long>(static_cast<unsigned long long>(lo) + i * ustep)));
    return out;
  }
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item = trim(item);
    if (item.empty()) throw std::invalid_argument("list '" + s + "' has an empty value");
    if (out.size() >= kMaxSweepPoints)
      throw std::invalid_argument("list has more than " + std::to_string(kMaxSweepPoints) + " values");
    out.push_back(item);
  }
  if (!s.empty() && s.back() == ',') throw std::invalid_argument("list '" + s + "' has an empty value");
  return out;
}

std::pair<std::string, std::vector<std::string>> parse_sweep(const std::string& arg) {
  const size_t eq = arg.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument("--sweep '" + arg + "' must be section.key=SPEC");
  const std::string key = trim(arg.substr(0, eq));
  if (key.find('.') == std::string::npos)
    throw std::invalid_argument("--sweep '" + arg + "': the key must be section.key");
  return {key, parse_spec(arg.substr(eq + 1))};
}

std::string point_id(const KeyValues& shown) {
  std::string id;
  for (const auto& [k, v] : shown) {
    if (!id.empty()) id += "_";
    id += k + "-" + v;
  }
  std::string safe;
  bool changed = false;
  for (const char c : id) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '-' || c == '_' || c == '+';
    safe += ok ? c : '~';
    changed |= !ok;
  }
  if (safe.empty()) safe = "default";
  if (changed || safe.size() > 200) {  // keep ids distinct: FNV-1a of the exact text
    uint64_t h = 1469598103934665603ull;
    for (const char c : id) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    char buf[24];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    if (safe.size() > 200) safe.resize(200);
    safe += std::string("~") + buf;
  }
  return safe;
}

std::vector<Point> cross_product(const std::vector<std::pair<std::string, std::vector<std::string>>>& sweeps) {
  // The number of points, before anything is allocated for them.
  long double total = 1;
  std::string sizes;
  for (const auto& [key, values] : sweeps) {
    sizes += (sizes.empty() ? "" : " x ") + std::to_string(values.size());
    total *= static_cast<long double>(values.size());
  }
  if (total > static_cast<long double>(kMaxSweepPoints)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.0Lf", total);
    throw std::invalid_argument("the sweeps give " + sizes + " = " + buf + " points; allowed: at most " +
                                std::to_string(kMaxSweepPoints));
  }
  std::vector<Point> pts(1);
  for (const auto& [key, values] : sweeps) {  // the first sweep varies slowest
    std::vector<Point> next;
    for (const Point& p : pts)
      for (const std::string& v : values) {
        Point q = p;
        bool replaced = false;
        for (auto& kv : q.shown)
          if (kv.first == key) { kv.second = v; replaced = true; }
        if (replaced) throw std::invalid_argument("key '" + key + "' swept twice");
        q.shown.emplace_back(key, v);
        q.sets.emplace_back(key, v);
        next.push_back(std::move(q));
      }
    pts = std::move(next);
  }
  for (Point& p : pts) p.id = point_id(p.shown);
  return pts;
}

fs::path point_dir(const Plan& p, const Point& pt) { return p.out / "points" / pt.id; }

KeyValues point_sets(const Plan& p, const Point& pt) {
  // One --set per key: the global ones, overridden by the point's own (last one wins).
  KeyValues sets = p.sets;
  for (const auto& [k, v] : pt.sets) {
    bool found = false;
    for (auto& kv : sets)
      if (kv.first == k) { kv.second = v; found = true; }
    if (!found) sets.emplace_back(k, v);
  }
  return sets;
}

Config plan_config(const Plan& p) { return p.config.empty() ? Config{} : load_config_file(p.config); }

Config point_config(const Config& base, const Plan& p, const Point& pt) {
  Config c = base;
  for (const auto& [k, v] : point_sets(p, pt)) set_key(c, k, v, "--set '" + k + "=" + v + "'");
  return c;
}

std::vector<std::string> point_argv(const Plan& p, const Point& pt) {
  const KeyValues sets = point_sets(p, pt);
  std::vector<std::string> a{p.platform};
  if (!p.config.empty()) { a.push_back("--config"); a.push_back(p.config); }
  for (const auto& [k, v] : sets) { a.push_back("--set"); a.push_back(k + "=" + v); }
  for (const std::string& x : pt.extra_args) a.push_back(x);
  // The point's directory is its run folder (report.json, config.ini, log.txt, summary.txt);
  // --force: a point run again replaces its own earlier files.
  a.push_back("--outdir");
  a.push_back(point_dir(p, pt).string());
  a.push_back("--force");
  if (!pt.software) a.push_back("--no-software");
  a.push_back("-q");
  return a;
}

std::vector<std::string> run_argv(const Plan& p, const Point& pt) {
  std::vector<std::string> a = point_argv(p, pt);
  a.push_back("--threads");
  a.push_back(std::to_string(p.threads));
  return a;
}

std::string report_sum_text(const std::string& report) {
  return std::to_string(posix_cksum(report)) + " " + std::to_string(report.size()) + " report.json\n";
}

bool point_done(const Plan& p, const Point& pt, Json* report) {
  const fs::path d = point_dir(p, pt);
  std::error_code ec;
  if (!fs::exists(d / "report.json", ec)) return false;
  if (read_text(d / "args.txt") != args_text(point_argv(p, pt))) return false;
  // The checksum written when the point's run ended (run_plan, or the job line's cksum): a
  // report changed, truncated or copied in since is not trusted.
  const std::string text = read_text(d / "report.json");
  if (read_text(d / "report.sum") != report_sum_text(text)) return false;
  Json r;
  std::string err;
  if (!parse_json(text, r, err)) return false;
  for (const char* k : {"complete", "particles", "steps", "columns", "simulated_time_s", "time_per_step_s",
                        "binding_unit", "units", "pci", "lost_particles", "slot_overflows", "saturations", "config",
                        "wall_time_s"})
    if (field(r, k).is_null()) return false;
  if (members(field(r, "units")).empty() || num(r, "complete") != 1.0) return false;
  // The report must be of this point's run: its configuration is the point's, key for key (the
  // text print_config gives the point's configuration, the line naming its source aside).
  std::string want;
  try {
    want = print_config(point_config(plan_config(p), p, pt));
  } catch (const ConfigError&) {
    return false;
  }
  const std::string got = demvp::text(r, "config");
  if (got.find('\n') == std::string::npos || got.substr(got.find('\n')) != want.substr(want.find('\n')))
    return false;
  if (report) *report = std::move(r);
  return true;
}

PointResult load_point(const Plan& p, const Point& pt) {
  PointResult res;
  const fs::path d = point_dir(p, pt);
  const std::string rc = trim(read_text(d / "exit_code"));
  long long code = -1;
  if (parse_int(rc, code)) res.exit_code = static_cast<int>(code);
  if (point_done(p, pt, &res.report)) {
    res.status = "ok";
    res.exit_code = 0;
    return res;
  }
  std::error_code ec;
  if (!fs::exists(d / "args.txt", ec) || rc.empty()) {
    res.status = "missing";
    res.error = "not run";
    return res;
  }
  res.status = "failed";
  // The platform's own message ("dem_platform: ..."), else the last line of its stderr.
  std::stringstream ss(read_text(d / "stderr.txt"));
  std::string line, last;
  while (std::getline(ss, line)) {
    line = trim(line);
    if (line.rfind("dem_platform", 0) == 0) { res.error = line; break; }
    if (!line.empty()) last = line;
  }
  if (res.error.empty()) res.error = last;
  if (res.error.empty())
    res.error = res.exit_code == 0 ? "report missing or incomplete" : "exit code " + std::to_string(res.exit_code);
  return res;
}

int run_command(const std::vector<std::string>& argv, const std::string& out_file, const std::string& err_file) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> av;
  for (const std::string& s : argv) av.push_back(const_cast<char*>(s.c_str()));
  av.push_back(nullptr);
  pid_t pid = 0;
  const bool path = argv[0].find('/') == std::string::npos;
  const int e = path ? posix_spawnp(&pid, av[0], &fa, nullptr, av.data(), environ)
                     : posix_spawn(&pid, av[0], &fa, nullptr, av.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (e != 0) return 127;
  int st = 0;
  while (waitpid(pid, &st, 0) < 0)
    if (errno != EINTR) return 127;
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

int run_gnuplot(const fs::path& dir, const std::string& script, const std::string& vars) {
  if (!fs::is_regular_file(script)) {
    std::fprintf(stderr, "dem_explore: warning: gnuplot script '%s' not found; no plot\n", script.c_str());
    return 1;
  }
  const int rc = run_command({"gnuplot", "-e", vars, script}, (dir / "gnuplot.out").string(),
                             (dir / "gnuplot.err").string());
  if (rc != 0)
    std::fprintf(stderr, "dem_explore: warning: gnuplot failed (exit code %d, see %s); no plot\n", rc,
                 (dir / "gnuplot.err").c_str());
  return rc;
}

void write_study_file(const fs::path& f, const std::string& text) { write_text(f, text); }

namespace {
volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

// SIGINT and SIGTERM caught into g_stop_signal for the life of a plan's run (no SA_RESTART:
// waitpid returns at once); the previous handlers come back at its end.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;
    sigaction(SIGINT, &sa, &m_old_int);
    sigaction(SIGTERM, &sa, &m_old_term);
  }
  ~StopSignals() {
    sigaction(SIGINT, &m_old_int, nullptr);
    sigaction(SIGTERM, &m_old_term, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction m_old_int {}, m_old_term {};
};

bool is_checkpoint_name(const std::string& n) {
  return n.rfind("checkpoint-", 0) == 0 && n.size() > 16 && n.compare(n.size() - 5, 5, ".ckpt") == 0;
}

// The latest checkpoint a signal left in point pt's directory, if its run had the same
// arguments (empty: none): a resumed sweep continues the point from there. The checkpoints of a
// run with other arguments (an earlier plan's) are removed: the point starts from step 0, and a
// later resume must not pick one of them.
fs::path resume_checkpoint(const Plan& p, const Point& pt) {
  const fs::path d = point_dir(p, pt);
  std::error_code ec;
  if (!fs::is_directory(d, ec)) return {};
  const bool same = read_text(d / "args.txt") == args_text(point_argv(p, pt));
  fs::path best;
  std::vector<fs::path> stale;
  for (const auto& e : fs::directory_iterator(d, ec)) {
    const std::string n = e.path().filename().string();
    if (!is_checkpoint_name(n) || !e.is_regular_file(ec)) continue;
    if (!same) stale.push_back(e.path());
    else if (best.empty() || n > best.filename().string()) best = e.path();
  }
  for (const fs::path& f : stale) fs::remove(f, ec);
  return best;
}

// The arguments of a point continued from checkpoint `ckpt`: the point's own without its
// configuration (--config, --set: the checkpoint's), with --restart.
std::vector<std::string> resume_argv(const Plan& p, const Point& pt, const fs::path& ckpt) {
  const std::vector<std::string> run = run_argv(p, pt);
  std::vector<std::string> a{run[0], "--restart", ckpt.string()};
  for (size_t i = 1; i < run.size(); ++i) {
    if ((run[i] == "--config" || run[i] == "--set") && i + 1 < run.size()) {
      ++i;
      continue;
    }
    a.push_back(run[i]);
  }
  return a;
}

// Starts point pt as a dem_platform subprocess in its directory (cleared of an earlier outcome),
// stdout and stderr to files there; returns its pid, or -1 with the reason in its stderr.txt.
// A point a signal stopped continues from its checkpoint (resume_checkpoint).
pid_t start_point(const Plan& p, const Point& pt) {
  const fs::path d = point_dir(p, pt);
  const fs::path ckpt = resume_checkpoint(p, pt);
  fs::create_directories(d);
  std::error_code ec;
  fs::remove(d / "report.json", ec);
  fs::remove(d / "report.sum", ec);
  fs::remove(d / "exit_code", ec);
  write_text(d / "args.txt", args_text(point_argv(p, pt)));
  const std::vector<std::string> argv = ckpt.empty() ? run_argv(p, pt) : resume_argv(p, pt, ckpt);
  write_text(d / "run_args.txt", args_text(argv));  // the command this run is
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string o = (d / "stdout.txt").string(), e = (d / "stderr.txt").string();
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, o.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, e.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addchdir_np(&fa, d.c_str());  // a signal's checkpoint goes here
  std::vector<char*> av;
  for (const std::string& s : argv) av.push_back(const_cast<char*>(s.c_str()));
  av.push_back(nullptr);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, av[0], &fa, nullptr, av.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (err == 0) return pid;
  write_text(d / "stderr.txt", "cannot start " + argv[0] + ": " + std::strerror(err) + "\n");
  return -1;
}

// One run of a plan: the points not yet done, at most `jobs` subprocesses at a time.
class PlanRunner {
 public:
  PlanRunner(const Plan& p, int jobs, bool progress, std::vector<PointResult>& results)
      : m_p(p), m_jobs(jobs), m_progress(progress), m_results(results) {}

  // The points done before (point_done) count as skipped; the others are to run.
  void skip_done() {
    m_results.assign(m_p.points.size(), PointResult{});
    for (size_t i = 0; i < m_p.points.size(); ++i) {
      if (point_done(m_p, m_p.points[i], &m_results[i].report)) {
        m_results[i].status = "ok";
        m_results[i].exit_code = 0;
        m_results[i].skipped = true;
        ++m_c.skipped;
      } else {
        m_todo.push_back(i);
      }
    }
  }
  // Points are left to start (and no signal came), or some still run.
  bool busy() const { return (m_next < m_todo.size() && !g_stop_signal) || !m_running.empty(); }
  // After a signal: the running simulations get it too, once.
  void forward_signal() {
    if (!g_stop_signal || m_forwarded) return;
    for (const auto& [pid, i] : m_running) kill(pid, g_stop_signal);
    m_forwarded = true;
  }
  // Starts points until `jobs` run (none after a signal).
  void start_points() {
    while (m_next < m_todo.size() && static_cast<int>(m_running.size()) < m_jobs && !g_stop_signal) {
      const size_t i = m_todo[m_next++];
      const pid_t pid = start_point(m_p, m_p.points[i]);
      if (pid < 0) finish(i, 127);
      else m_running[pid] = i;
    }
  }
  // Waits for a running point to end (after a signal: blocks; else looks again shortly) and
  // records its outcome.
  void wait_one() {
    if (m_running.empty()) return;
    int st = 0;
    const pid_t pid = waitpid(-1, &st, g_stop_signal ? 0 : WNOHANG);
    if (pid == 0) {  // nothing ended: look again shortly (a signal may have come in between)
      usleep(20000);
      return;
    }
    if (pid < 0) {
      if (errno == EINTR) return;
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    }
    auto it = m_running.find(pid);
    if (it == m_running.end()) return;
    const size_t i = it->second;
    m_running.erase(it);
    finish(i, WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st));
  }
  // The progress line on stderr (when asked for).
  void show() const {
    if (!m_progress) return;
    std::fprintf(stderr, "\rdem_explore: %zu/%zu points done, %zu running, %d failed, %d skipped   ",
                 m_finished + static_cast<size_t>(m_c.skipped), m_p.points.size(), m_running.size(), m_c.failed,
                 m_c.skipped);
    std::fflush(stderr);
  }
  RunCounts counts() const { return m_c; }

 private:
  // Point i ended with exit code `code`: its report's checksum and exit code are written beside
  // it and its outcome read back.
  void finish(size_t i, int code) {
    const fs::path d = point_dir(m_p, m_p.points[i]);
    std::error_code ec;
    if (code == 0 && fs::exists(d / "report.json", ec))
      write_text(d / "report.sum", report_sum_text(read_text(d / "report.json")));
    write_text(d / "exit_code", std::to_string(code) + "\n");
    m_results[i] = load_point(m_p, m_p.points[i]);
    if (m_results[i].status != "ok") {
      m_results[i].status = "failed";
      m_results[i].exit_code = code;
      ++m_c.failed;
    }
    ++m_c.run;
    ++m_finished;
  }

  const Plan& m_p;
  const int m_jobs;
  const bool m_progress;
  std::vector<PointResult>& m_results;
  RunCounts m_c;
  std::vector<size_t> m_todo;       // indices of the points to run, in plan order
  std::map<pid_t, size_t> m_running;  // pid -> point index
  size_t m_next = 0, m_finished = 0;  // into m_todo; points run to their end
  bool m_forwarded = false;
};

}  // namespace

RunCounts run_plan(const Plan& p, int jobs, bool progress, std::vector<PointResult>& results) {
  // SIGINT / SIGTERM: no new point starts, the running simulations get the same signal (each
  // stops at its next step boundary, writes its report marked incomplete and a checkpoint into
  // its point's directory, as a single run does), and run_plan returns once they have all
  // ended, with the signal in RunCounts::signal; the caller writes the results of the points done.
  const StopSignals stop;
  PlanRunner run(p, jobs, progress, results);
  run.skip_done();
  run.show();
  while (run.busy()) {
    run.forward_signal();
    run.start_points();
    run.show();
    run.wait_one();
  }
  run.show();
  if (progress) std::fprintf(stderr, "\n");
  RunCounts c = run.counts();
  c.signal = g_stop_signal;
  return c;
}

void write_plan(const Plan& p) {
  Json j = Json::object();
  j["platform"] = p.platform;
  j["config"] = p.config;
  Json sets = Json::array();
  for (const auto& [k, v] : p.sets) {
    Json kv = Json::array();
    kv.push_back(k);
    kv.push_back(v);
    sets.push_back(kv);
  }
  j["sets"] = sets;
  Json keys = Json::array();
  for (const std::string& k : p.keys) keys.push_back(k);
  j["keys"] = keys;
  Json pts = Json::array();
  auto kvs = [](const KeyValues& v) {
    Json a = Json::array();
    for (const auto& [k, x] : v) {
      Json kv = Json::array();
      kv.push_back(k);
      kv.push_back(x);
      a.push_back(kv);
    }
    return a;
  };
  for (const Point& pt : p.points) {
    Json o = Json::object();
    o["id"] = pt.id;
    o["shown"] = kvs(pt.shown);
    o["sets"] = kvs(pt.sets);
    if (pt.software) o["software"] = true;
    pts.push_back(o);
  }
  j["points"] = pts;
  fs::create_directories(p.out);
  write_text(p.out / "sweep.json", dump_json(j) + "\n");
}

bool read_plan(const fs::path& dir, Plan& p, std::string& error) {
  Json j;
  if (!read_json_file((dir / "sweep.json").string(), j, error)) return false;
  auto kvs = [](const Json& a) {
    KeyValues v;
    for (const Json& kv : elements(a))
      if (kv.is_array() && kv.size() == 2) v.emplace_back(text(kv[0]), text(kv[1]));
    return v;
  };
  p = Plan{};
  p.platform = text(j, "platform");
  p.config = text(j, "config");
  p.sets = kvs(field(j, "sets"));
  for (const Json& k : elements(field(j, "keys"))) p.keys.push_back(text(k));
  for (const Json& o : elements(field(j, "points"))) {
    Point pt;
    pt.id = text(o, "id");
    pt.shown = kvs(field(o, "shown"));
    pt.sets = kvs(field(o, "sets"));
    pt.software = num(o, "software") == 1.0;
    p.points.push_back(pt);
  }
  p.out = fs::absolute(dir);
  if (p.platform.empty() || p.points.empty()) {
    error = (dir / "sweep.json").string() + ": no platform or no points";
    return false;
  }
  return true;
}

std::string shell_quote(const std::string& s) {
  bool plain = !s.empty();
  for (const char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
          std::strchr("/._-+=:,@%", c)))
      plain = false;
  if (plain) return s;
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void emit_jobs(const Plan& p, const fs::path& jobs_file, const std::string& explore) {
  std::string text;
  for (const Point& pt : p.points) {
    if (point_done(p, pt, nullptr)) continue;  // resumable: done points are not emitted again
    // dem_explore --run-point: the point run as the built-in runner runs it (run_point_of_plan):
    // in its directory, continued from its latest checkpoint when a signal stopped it, its
    // report's checksum and exit code written beside it.
    text += shell_quote(explore) + " --out " + shell_quote(p.out.string()) + " --run-point " + shell_quote(pt.id) +
            " --threads " + std::to_string(p.threads) + " -q\n";
  }
  if (jobs_file.has_parent_path()) fs::create_directories(jobs_file.parent_path());
  write_text(jobs_file, text);
}

int run_point_of_plan(const Plan& p, const std::string& id, bool quiet) {
  Plan one = p;
  one.points.clear();
  for (const Point& pt : p.points)
    if (pt.id == id) one.points.push_back(pt);
  if (one.points.empty()) return -1;
  std::vector<PointResult> res;
  const RunCounts c = run_plan(one, 1, false, res);
  const PointResult& r = res.front();
  if (c.signal) {
    if (!quiet)
      std::fprintf(stderr, "dem_explore: point %s stopped by signal %d (its checkpoint is in %s); run the same "
                   "command again to continue it\n", id.c_str(), c.signal, point_dir(one, one.points.front()).c_str());
    return 128 + c.signal;
  }
  if (r.status == "ok") {
    if (!quiet && r.skipped) std::printf("dem_explore: point %s is done already\n", id.c_str());
    return 0;
  }
  std::fprintf(stderr, "dem_explore: point %s %s (exit code %d): %s\n", id.c_str(), r.status.c_str(), r.exit_code,
               r.error.c_str());
  return r.exit_code > 0 ? r.exit_code : 1;
}

std::string scalar_text(const Json& j) {
  if (j.is_null()) return "";
  if (j.is_string()) return text(j);
  if (j.is_boolean()) return j.get<bool>() ? "1" : "0";  // as every study CSV writes a flag
  return trim(dump_json(j, 0));
}

namespace {

struct Row {
  std::vector<std::string> names;
  std::vector<Json> values;
  void add(const std::string& n, Json v) {
    names.push_back(n);
    values.push_back(std::move(v));
  }
};

Row make_row(const Plan& p, const Config& base, const Point& pt, const PointResult& r) {
  Row row;
  row.add("id", pt.id);
  for (const std::string& k : p.keys) {
    std::string v;
    for (const auto& kv : pt.shown)
      if (kv.first == k) v = kv.second;
    row.add(k, typed(v));
  }
  row.add("status", r.status);
  row.add("exit_code", r.exit_code);
  row.add("error", r.error);
  const bool ok = r.status == "ok";
  const Json& rep = r.report;
  auto get = [&](const std::string& n, const Json& v) { row.add(n, ok ? v : Json()); };
  get("particles", field(rep, "particles"));
  get("steps", field(rep, "steps"));
  get("columns", field(rep, "columns"));
  get("time_per_step_s", field(rep, "time_per_step_s"));
  get("simulated_time_s", field(rep, "simulated_time_s"));
  get("binding_unit", field(rep, "binding_unit"));
  // The point's configuration: its settings, read through the key table, not from the report.
  const Config cfg = point_config(base, p, pt);
  double ccu_util = 0;
  const int nccu = cfg.fpga.ccus;
  for (int i = 0; i < nccu; ++i) ccu_util += num(field(rep, "units", ccu_unit_name(i)), "utilisation");
  get("util_contact_check", ok && nccu ? Json(ccu_util / nccu) : Json());
  for (const char* u : {"force_update_unit", "movement_update_unit", "interface_unit", "write_back_unit"}) {
    std::string n = u;
    n = "util_" + n.substr(0, n.size() - 5);
    get(n, field(rep, "units", u, "utilisation"));
  }
  get("pci_utilisation", field(rep, "pci", "utilisation"));
  get("pci_bytes", field(rep, "pci", "bytes"));
  get("lost_particles", field(rep, "lost_particles"));
  get("slot_overflows", field(rep, "slot_overflows"));
  get("saturations", field(rep, "saturations", "total"));
  // Several boards (docs/multiboard.md): empty for one board.
  get("boards", field(rep, "boards"));
  get("binding_resource", field(rep, "binding_resource"));
  get("exchange_bytes_per_step", field(rep, "exchange", "bytes_per_step"));
  get("exchange_hidden_share", field(rep, "exchange", "hidden_share"));
  get("exchange_exposed_s", field(rep, "exchange", "exposed_s"));
  get("bus_share_of_compute", field(rep, "exchange", "bus_share_of_compute"));
  if (ok) {
    const resources::Estimate e = resources::estimate(priced_design(cfg, cfg.fpga.bram_capacity));
    row.add("slices", e.slices);
    row.add("brams", e.brams);
    row.add("fits", e.fits);
  } else {
    row.add("slices", Json());
    row.add("brams", Json());
    row.add("fits", Json());
  }
  get("wall_time_s", field(rep, "wall_time_s"));
  return row;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

int write_results(const Plan& p, const std::vector<PointResult>& results) {
  const Config base = plan_config(p);
  std::string csv;
  Json rows = Json::array();
  int bad = 0;
  for (size_t i = 0; i < p.points.size(); ++i) {
    const Row row = make_row(p, base, p.points[i], results[i]);
    if (results[i].status != "ok") ++bad;
    if (i == 0) {
      for (size_t c = 0; c < row.names.size(); ++c) csv += (c ? "," : "") + csv_field(row.names[c]);
      csv += "\n";
    }
    Json o = Json::object();
    for (size_t c = 0; c < row.names.size(); ++c) {
      csv += (c ? "," : "") + csv_field(scalar_text(row.values[c]));
      o[row.names[c]] = row.values[c];
    }
    csv += "\n";
    rows.push_back(o);
  }
  write_text(p.out / "results.csv", csv);
  Json j = Json::object();
  j["points"] = static_cast<int64_t>(p.points.size());
  j["failed"] = bad;
  j["rows"] = rows;
  write_text(p.out / "results.json", dump_json(j) + "\n");
  return bad;
}

int run_study_plan(const Plan& p, int jobs, bool progress, bool quiet, std::vector<PointResult>& res,
                   RunCounts& counts) {
  write_plan(p);
  counts = run_plan(p, jobs, progress, res);
  const int bad = write_results(p, res);
  if (!quiet)
    std::printf("dem_explore: %zu points: %d run, %d skipped, %d failed; results in %s\n", p.points.size(),
                counts.run, counts.skipped, bad, (p.out / "results.csv").c_str());
  for (size_t i = 0; i < res.size(); ++i)
    if (res[i].status != "ok")
      std::fprintf(stderr, "dem_explore: point %s %s (exit code %d): %s\n", p.points[i].id.c_str(),
                   res[i].status.c_str(), res[i].exit_code, res[i].error.c_str());
  return bad;
}

std::string csv_number(double v, const char* f) {
  return std::isfinite(v) ? io::format_number(v, f) : "";
}

}  // namespace demvp::explore
