#include "outputs/run_record.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "config/config.hpp"
#include "top/report.hpp"

namespace demvp {

namespace fs = std::filesystem;

const std::vector<std::string>& RunRecord::names() {
  static const std::vector<std::string> list{"report.json", "config.ini", "log.txt", "summary.txt"};
  return list;
}

bool RunRecord::writes(const std::string& name) {
  for (const std::string& n : names())
    if (name == n) return true;
  return false;
}

bool RunRecord::holds_run(const std::string& dir) {
  std::error_code ec;
  for (const std::string& f : names())
    if (fs::exists(fs::path(dir) / f, ec)) return true;
  return false;
}

namespace {

// The number after the highest numbered entry under the root (1 when there is none).
long next_number(const char* root) {
  std::error_code ec;
  long next = 1;
  for (const auto& e : fs::directory_iterator(root, ec)) {
    const std::string n = e.path().filename().string();
    if (!n.empty() && n.size() <= 9 && n.find_first_not_of("0123456789") == std::string::npos)
      next = std::max(next, std::stol(n) + 1);
  }
  return next;
}

std::string numbered(const char* root, long n) {
  char name[32];
  std::snprintf(name, sizeof name, "%s/%04ld", root, n);
  return name;
}

}  // namespace

std::string RunRecord::next_folder() { return numbered(kRoot, next_number(kRoot)); }

void RunRecord::check(const std::string& outdir, bool force) {
  if (outdir.empty()) return;
  struct stat st {};
  if (::stat(outdir.c_str(), &st) != 0) return;  // a new name: created
  if (!S_ISDIR(st.st_mode))
    throw ConfigError("--outdir '" + echo_value(outdir) + "' is not a directory; allowed: a directory or a new name");
  if (holds_run(outdir) && !force)
    throw ConfigError("--outdir '" + echo_value(outdir) +
                      "' already holds a run (report.json, config.ini, log.txt); allowed: a new folder, or "
                      "--force to replace that run's files");
}

RunRecord RunRecord::create(const std::string& outdir) {
  std::error_code ec;
  if (!outdir.empty()) {
    fs::create_directories(outdir, ec);
    if (ec) throw std::runtime_error("--outdir '" + outdir + "': cannot create it: " + ec.message());
    return RunRecord(outdir);
  }
  fs::create_directories(kRoot, ec);
  if (ec) throw std::runtime_error(std::string("cannot create '") + kRoot + "': " + ec.message());
  long next = next_number(kRoot);
  for (int tries = 0; tries < 1000; ++tries, ++next) {
    const std::string name = numbered(kRoot, next);
    if (::mkdir(name.c_str(), 0777) == 0) return RunRecord(name);
    if (errno != EEXIST) throw std::runtime_error("cannot create '" + name + "': " + std::strerror(errno));
  }
  throw std::runtime_error(std::string("cannot find a free run folder under '") + kRoot + "'");
}

void RunRecord::write(const char* name, const std::string& text) const {
  std::string err;
  if (!write_file_atomic(path(name), text, err)) throw std::runtime_error(err);
}

StepLog::StepLog(const std::string& path, int64_t every, const std::string& header) : m_path(path), m_every(every) {
  m_f = open_tmp_for_writing(path);
  if (!m_f) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  std::fprintf(m_f, "%s# %8s %14s %14s %10s %8s %10s\n", header.c_str(), "step", "time_s", "kinetic_J", "contacts",
               "lost", "wall_s");
  std::fflush(m_f);
}

StepLog::~StepLog() {
  if (m_f) std::fclose(m_f);
}

void StepLog::row(int64_t step, double time_s, double kinetic_j, uint64_t contacts, uint64_t lost, double wall_s) {
  if (!m_f || step == m_last) return;
  m_last = step;
  m_ok &= std::fprintf(m_f, "  %8lld %14.8e %14.8e %10llu %8llu %10.3f\n", static_cast<long long>(step), time_s,
                       kinetic_j, static_cast<unsigned long long>(contacts), static_cast<unsigned long long>(lost),
                       wall_s) > 0;
  m_ok &= std::fflush(m_f) == 0;
}

bool StepLog::finish(std::string& error) {
  if (!m_f) return m_ok;
  const bool closed = std::fclose(m_f) == 0;
  m_f = nullptr;
  if (!(m_ok && closed)) error = "cannot write '" + m_path + "' (disk full?)";
  return m_ok && closed;
}

}  // namespace demvp
