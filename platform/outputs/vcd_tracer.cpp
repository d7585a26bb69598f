#include "outputs/vcd_tracer.hpp"

#include "io/output_set.hpp"
#include "top/report.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sysc/kernel/sc_spawn.h>

namespace demvp {

VcdTracer::VcdTracer(sc_core::sc_module_name name, std::string path, int64_t first_step,
                     int64_t last_step, uint64_t max_bytes)
    : sc_core::sc_module(name), m_path(std::move(path)), m_tmp(io::temp_name(m_path)),
      m_first(first_step), m_last(last_step), m_max_bytes(max_bytes) {}

VcdTracer::~VcdTracer() {
  if (m_file) {
    std::fclose(m_file);
    std::remove(m_tmp.c_str());
  }
}

static std::string vcd_id(size_t n) {
  std::string id;
  do {
    id += static_cast<char>('!' + n % 94);
    n /= 94;
  } while (n);
  return id;
}

void VcdTracer::watch(const sc_core::sc_signal_in_if<bool>& s, const std::string& path) {
  m_vars.push_back({path, vcd_id(m_vars.size()), 1, &s, nullptr, nullptr});
}
void VcdTracer::watch(const sc_core::sc_signal_in_if<int>& s, const std::string& path, int bits) {
  m_vars.push_back({path, vcd_id(m_vars.size()), bits, nullptr, &s, nullptr});
}
void VcdTracer::watch(const sc_core::sc_signal_in_if<unsigned>& s, const std::string& path, int bits) {
  m_vars.push_back({path, vcd_id(m_vars.size()), bits, nullptr, nullptr, &s});
}

void VcdTracer::start_of_simulation() {
  m_file = open_tmp_for_writing(m_tmp);
  if (!m_file) {
    m_failed = true;
    m_error = "cannot write VCD '" + m_path + "': " + std::strerror(errno);
    return;
  }
  std::vector<const sc_core::sc_event*> changed;
  for (const Var& v : m_vars) changed.push_back(changed_event(v));
  spawn_watchers(changed, m_step, "vcd", [this](size_t i) { on_change(i); }, [this] { on_step(); });
  header();
  on_step();
}

bool VcdTracer::active() const {
  if (m_failed || !m_file) return false;
  const int64_t s = m_step ? m_step->read() : 0;
  return s >= m_first && s <= m_last;
}

void VcdTracer::put(const std::string& s) {
  if (m_failed) return;
  m_bytes += s.size();
  if (m_bytes > m_max_bytes) {
    m_failed = true;
    m_error = "VCD '" + m_path + "' would exceed the cap of " + std::to_string(m_max_bytes) +
              " bytes (--vcd-max-bytes); narrow --trace-steps";
    return;
  }
  if (std::fwrite(s.data(), 1, s.size(), m_file) != s.size()) {
    m_failed = true;
    m_error = "cannot write VCD '" + m_path + "': " + std::strerror(errno);
  }
}

void VcdTracer::header() {
  // Nested scopes from the dotted paths.
  std::vector<size_t> order(m_vars.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return m_vars[a].path.substr(0, m_vars[a].path.rfind('.')) <
           m_vars[b].path.substr(0, m_vars[b].path.rfind('.'));
  });
  put("$version demvp platform $end\n$timescale 1ps $end\n");
  std::vector<std::string> open;
  for (size_t i : order) {
    const std::string& p = m_vars[i].path;
    std::vector<std::string> parts;
    size_t start = 0, dot;
    while ((dot = p.find('.', start)) != std::string::npos) {
      parts.push_back(p.substr(start, dot - start));
      start = dot + 1;
    }
    const std::string leaf = p.substr(start);
    size_t common = 0;
    while (common < open.size() && common < parts.size() && open[common] == parts[common]) ++common;
    while (open.size() > common) {
      put("$upscope $end\n");
      open.pop_back();
    }
    for (size_t j = common; j < parts.size(); ++j) {
      put("$scope module " + parts[j] + " $end\n");
      open.push_back(parts[j]);
    }
    put("$var " + std::string(m_vars[i].bits == 1 ? "wire" : "integer") + " " +
        std::to_string(m_vars[i].bits) + " " + m_vars[i].id + " " + leaf + " $end\n");
  }
  while (!open.empty()) {
    put("$upscope $end\n");
    open.pop_back();
  }
  put("$enddefinitions $end\n");
  m_header_done = true;
}

void VcdTracer::emit_time() {
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  if (m_time_written && now == m_last_time) return;
  m_time_written = true;
  m_last_time = now;
  put("#" + std::to_string(static_cast<uint64_t>(now.value())) + "\n");
}

void VcdTracer::emit_value(const Var& v) {
  if (v.b) {
    put(std::string(v.b->read() ? "1" : "0") + v.id + "\n");
    return;
  }
  const uint64_t u = v.i ? static_cast<uint64_t>(static_cast<int64_t>(v.i->read())) : v.u->read();
  std::string bits;
  for (int i = v.bits - 1; i >= 0; --i) bits += ((u >> i) & 1u) ? '1' : '0';
  const size_t first = bits.find('1');
  put("b" + (first == std::string::npos ? std::string("0") : bits.substr(first)) + " " + v.id + "\n");
}

void VcdTracer::on_change(size_t var) {
  // The window's last instant shows every value as it is after all that happened at that time:
  // a change in the same delta as the step counter's, or later at the same time, is kept
  // (the units end their last jobs in the delta in which the step ends).
  const bool closing = m_file && !m_failed &&
                       (m_was_active || (m_closed && sc_core::sc_time_stamp() == m_closed_time));
  if (!active() && !closing) return;
  emit_time();
  emit_value(m_vars[var]);
}

void VcdTracer::on_step() {
  const bool now_active = active();
  if (now_active && !m_was_active) {  // window opens: dump every value
    emit_time();
    put("$dumpvars\n");
    for (const Var& v : m_vars) emit_value(v);
    put("$end\n");
  }
  if (!now_active && m_was_active) {  // the window's end time
    emit_time();
    m_closed = true;
    m_closed_time = sc_core::sc_time_stamp();
  }
  m_was_active = now_active;
}

bool VcdTracer::finish(std::string& error) {
  if (m_file) {
    if (!m_failed && m_was_active) emit_time();
    if (std::fclose(m_file) != 0 && !m_failed) {
      m_failed = true;
      m_error = "cannot write VCD '" + m_path + "': " + std::strerror(errno);
    }
    m_file = nullptr;
  }
  return finish_atomic(m_tmp, m_path, m_failed ? m_error : std::string(), error);
}

}  // namespace demvp
