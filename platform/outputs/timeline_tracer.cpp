#include "outputs/timeline_tracer.hpp"

#include "io/output_set.hpp"
#include "top/report.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <sysc/kernel/sc_spawn.h>

namespace demvp {

namespace {

// Simulated time in µs with the picosecond digits, as the trace-event format wants.
std::string micros(uint64_t ps) {
  char b[40];
  std::snprintf(b, sizeof b, "%llu.%06llu", static_cast<unsigned long long>(ps / 1000000),
                static_cast<unsigned long long>(ps % 1000000));
  return b;
}

uint64_t now_ps() { return static_cast<uint64_t>(sc_core::sc_time_stamp().value()); }

std::string json_string(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

}  // namespace

int64_t TimelineTracer::Var::value() const {
  return b ? static_cast<int64_t>(b->read()) : i ? static_cast<int64_t>(i->read()) : static_cast<int64_t>(u->read());
}

TimelineTracer::TimelineTracer(sc_core::sc_module_name name, std::string path, int64_t first_step,
                               int64_t last_step, uint64_t max_bytes)
    : sc_core::sc_module(name), m_path(std::move(path)), m_tmp(io::temp_name(m_path)),
      m_first(first_step), m_last(last_step), m_max_bytes(max_bytes) {
  m_file = open_tmp_for_writing(m_tmp);
  if (!m_file) throw std::runtime_error("--timeline: cannot write '" + m_path + "': " + std::strerror(errno));
}

TimelineTracer::~TimelineTracer() {
  if (m_file) {
    std::fclose(m_file);
    std::remove(m_tmp.c_str());
  }
}

void TimelineTracer::add(Var v) {
  const size_t dot = v.path.rfind('.');
  const std::string scope = v.path.substr(0, dot);
  v.leaf = v.path.substr(dot + 1);
  auto it = m_track_of.find(scope);
  if (it == m_track_of.end()) {
    // top.board<b>.<name>: process b + 1; anything else (top.pci_bus): process 0.
    Track t;
    t.pid = 0;
    t.tid = static_cast<int>(m_tracks.size()) + 1;
    t.name = scope.substr(scope.find('.') + 1);
    const std::string board = "top.board";
    if (scope.compare(0, board.size(), board) == 0) {
      const size_t end = scope.find('.', board.size());
      t.pid = std::stoi(scope.substr(board.size(), end - board.size())) + 1;
      t.name = scope.substr(end + 1);
      m_processes[t.pid] = "board " + std::to_string(t.pid - 1);
    } else {
      m_processes[0] = "PCI bus";
    }
    it = m_track_of.emplace(scope, m_tracks.size()).first;
    m_tracks.push_back(t);
  }
  v.track = it->second;
  m_vars.push_back(std::move(v));
}

void TimelineTracer::watch(const sc_core::sc_signal_in_if<bool>& s, const std::string& path) {
  Var v;
  v.path = path;
  v.b = &s;
  add(std::move(v));
}
void TimelineTracer::watch(const sc_core::sc_signal_in_if<int>& s, const std::string& path, int) {
  Var v;
  v.path = path;
  v.i = &s;
  add(std::move(v));
}
void TimelineTracer::watch(const sc_core::sc_signal_in_if<unsigned>& s, const std::string& path, int) {
  Var v;
  v.path = path;
  v.u = &s;
  add(std::move(v));
}
void TimelineTracer::name_values(const std::string& path, const std::map<int, std::string>& names) {
  for (Var& v : m_vars)
    if (v.path == path) v.names = names;
}

void TimelineTracer::start_of_simulation() {
  // Which signals make a track's slices: a busy flag (named by the column signal beside it),
  // else a signal with named values, else a column signal (a block RAM's). The rest: counters.
  for (size_t i = 0; i < m_vars.size(); ++i) {
    Track& t = m_tracks[m_vars[i].track];
    if (m_vars[i].b && t.busy < 0) t.busy = static_cast<long>(i);
    else if (!m_vars[i].names.empty() && t.named < 0) t.named = static_cast<long>(i);
    else if (m_vars[i].leaf == "column" && t.column < 0) t.column = static_cast<long>(i);
  }
  for (size_t i = 0; i < m_vars.size(); ++i) {
    const Track& t = m_tracks[m_vars[i].track];
    const long me = static_cast<long>(i);
    m_vars[i].counter = me != t.busy && me != t.column && !(me == t.named && t.busy < 0);
  }
  put("{\"displayTimeUnit\":\"ns\",\"otherData\":{\"generator\":\"demvp dem_platform\","
      "\"time\":\"simulated\",\"trace_steps\":\"" + std::to_string(m_first) + ":" +
      std::to_string(m_last) + "\"},\n\"traceEvents\":[\n");
  for (const auto& [pid, name] : m_processes) {
    event("{\"ph\":\"M\",\"pid\":" + std::to_string(pid) + ",\"name\":\"process_name\",\"args\":{\"name\":" + json_string(name) + "}}");
    event("{\"ph\":\"M\",\"pid\":" + std::to_string(pid) + ",\"name\":\"process_sort_index\",\"args\":{\"sort_index\":" + std::to_string(pid) + "}}");
  }
  for (const Track& t : m_tracks) {
    const std::string id = "\"pid\":" + std::to_string(t.pid) + ",\"tid\":" + std::to_string(t.tid);
    event("{\"ph\":\"M\"," + id + ",\"name\":\"thread_name\",\"args\":{\"name\":" + json_string(t.name) + "}}");
    event("{\"ph\":\"M\"," + id + ",\"name\":\"thread_sort_index\",\"args\":{\"sort_index\":" + std::to_string(t.tid) + "}}");
  }
  std::vector<const sc_core::sc_event*> changed;
  for (const Var& v : m_vars) changed.push_back(changed_event(v));
  spawn_watchers(changed, m_step, "timeline", [this](size_t i) { on_change(i); }, [this] { on_step(); });
  on_step();
}

bool TimelineTracer::active() const {
  if (m_failed) return false;
  const int64_t s = m_step ? m_step->read() : 0;
  return s >= m_first && s <= m_last;
}

void TimelineTracer::put(const std::string& s, bool last) {
  if (m_failed) return;
  m_bytes += s.size();
  if (m_bytes + (last ? 0 : 4) > m_max_bytes) {  // 4: room for the closing "\n]}\n"
    fail("timeline '" + m_path + "' would exceed the cap of " + std::to_string(m_max_bytes) +
         " bytes (--timeline-max-bytes); narrow --trace-steps");
    return;
  }
  if (std::fwrite(s.data(), 1, s.size(), m_file) != s.size())
    fail("cannot write timeline '" + m_path + "': " + std::strerror(errno));
}

void TimelineTracer::fail(const std::string& why) {
  m_failed = true;
  m_error = why;
  if (m_file) {  // give the disk back now; finish() reports
    std::fclose(m_file);
    m_file = nullptr;
  }
  std::remove(m_tmp.c_str());
}

void TimelineTracer::event(const std::string& json) {
  put(m_first_event ? json : ",\n" + json);
  m_first_event = false;
}

void TimelineTracer::counter(const Var& v) {
  const Track& t = m_tracks[v.track];
  event("{\"ph\":\"C\",\"pid\":" + std::to_string(t.pid) + ",\"ts\":" + micros(now_ps()) +
        ",\"name\":" + json_string(t.name + "." + v.leaf) + ",\"args\":{\"value\":" +
        std::to_string(v.value()) + "}}");
}

void TimelineTracer::close(Track& t) {
  if (!t.open) return;
  t.open = false;
  event("{\"ph\":\"X\",\"pid\":" + std::to_string(t.pid) + ",\"tid\":" + std::to_string(t.tid) +
        ",\"ts\":" + micros(t.start_ps) + ",\"dur\":" + micros(now_ps() - t.start_ps) +
        ",\"name\":" + json_string(t.slice) + ",\"args\":{\"step\":" + std::to_string(t.start_step) + "}}");
}

void TimelineTracer::update(Track& t) {
  bool on = false;
  std::string name;
  if (t.busy >= 0) {
    on = m_vars[static_cast<size_t>(t.busy)].value() != 0;
    name = t.column >= 0 ? "column " + std::to_string(m_vars[static_cast<size_t>(t.column)].value())
                         : m_vars[static_cast<size_t>(t.busy)].leaf;
  } else if (t.named >= 0) {
    const Var& v = m_vars[static_cast<size_t>(t.named)];
    const auto it = v.names.find(static_cast<int>(v.value()));
    on = it != v.names.end();
    if (on) name = it->second;
  } else if (t.column >= 0) {
    const int64_t c = m_vars[static_cast<size_t>(t.column)].value();
    on = c >= 0;
    name = "column " + std::to_string(c);
  }
  if (t.open && (!on || name != t.slice)) close(t);
  if (on && !t.open) {
    t.open = true;
    t.slice = name;
    t.start_ps = now_ps();
    t.start_step = m_step ? m_step->read() : 0;
  }
}

void TimelineTracer::on_change(size_t var) {
  if (!m_window || !active()) return;  // opening and closing are on_step's
  const Var& v = m_vars[var];
  if (v.counter) counter(v);
  else update(m_tracks[v.track]);
}

void TimelineTracer::on_step() {
  const bool now_active = active();
  if (now_active && !m_window) {  // the window opens: every track and counter as it is now
    for (Track& t : m_tracks) update(t);
    for (const Var& v : m_vars)
      if (v.counter) counter(v);
  }
  if (!now_active && m_window)
    for (Track& t : m_tracks) close(t);
  m_window = now_active;
}

bool TimelineTracer::finish(std::string& error) {
  if (m_window)
    for (Track& t : m_tracks) close(t);
  m_window = false;
  put("\n]}\n", true);
  if (m_file) {
    if (std::fclose(m_file) != 0 && !m_failed) fail("cannot write timeline '" + m_path + "': " + std::strerror(errno));
    m_file = nullptr;
  }
  return finish_atomic(m_tmp, m_path, m_failed ? m_error : std::string(), error);
}

}  // namespace demvp
