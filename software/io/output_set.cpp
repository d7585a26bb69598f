#include "io/output_set.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "config/config.hpp"

namespace demvp::io {

namespace fs = std::filesystem;

namespace {

std::string kind_of(const struct stat& st) {
  if (S_ISLNK(st.st_mode)) return "a symbolic link";
  if (S_ISFIFO(st.st_mode)) return "a FIFO";
  if (S_ISCHR(st.st_mode)) return "a character device";
  if (S_ISBLK(st.st_mode)) return "a block device";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  if (S_ISDIR(st.st_mode)) return "a directory";
  if (S_ISREG(st.st_mode)) return "a regular file";
  return "not a regular file";
}

[[noreturn]] void refuse(const std::string& option, const std::string& path, const std::string& why) {
  throw ConfigError(option + " '" + echo_value(path) + "': " + why);
}

// The path as the file system resolves it (symlinks in its directories followed), for
// comparing paths.
std::string canon(const std::string& p) {
  std::error_code ec;
  const fs::path a = fs::absolute(p, ec);
  if (ec) return p;
  const fs::path c = fs::weakly_canonical(a, ec);
  return ec ? a.lexically_normal().string() : c.string();
}

bool is_temp(const std::string& name, std::string& stem) {
  const std::string suffix = ".tmp";
  if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return false;
  stem = name.substr(0, name.size() - suffix.size());
  return true;
}

// Whether directory output `d` (canonical `dir`) writes the file at canonical path `p`, or
// uses it as a temporary name.
bool dir_writes(const OutputSet::Matcher& writes, const std::string& dir, const std::string& p) {
  const fs::path fp(p);
  if (fp.parent_path().string() != dir) return false;
  const std::string name = fp.filename().string();
  std::string stem;
  return writes(name) || (is_temp(name, stem) && writes(stem));
}

void writable_dir(const std::string& option, const std::string& path, const std::string& d, bool own) {
  const std::string what = own ? std::string("it") : "its directory '" + echo_value(d) + "'";
  struct stat st {};
  if (::stat(d.c_str(), &st) != 0)
    refuse(option, path, "cannot write into " + what + ": " + std::strerror(errno) +
                             (own ? std::string() : " (create it first: mkdir -p '" + echo_value(d) + "')"));
  if (!S_ISDIR(st.st_mode)) refuse(option, path, what + " is " + kind_of(st) + ", not a directory");
  if (::access(d.c_str(), W_OK | X_OK) != 0)
    refuse(option, path, "cannot write into " + what + ": " + std::strerror(errno));
}

}  // namespace

std::string temp_name(const std::string& path) { return path + ".tmp"; }

void OutputSet::input(const std::string& option, const std::string& path) {
  if (!path.empty()) m_inputs.push_back({option, path, nullptr});
}
void OutputSet::file(const std::string& option, const std::string& path) {
  if (!path.empty()) m_files.push_back({option, path, nullptr});
}
void OutputSet::dir(const std::string& option, const std::string& path, Matcher writes, bool create) {
  if (!path.empty()) m_dirs.push_back({option, path, std::move(writes), create});
}

void check_input_file(const std::string& option, const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) refuse(option, path, std::string("cannot read it: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode))
    refuse(option, path, "is " + kind_of(st) + "; allowed: a regular file (nothing is read from it)");
  if (::access(path.c_str(), R_OK) != 0) refuse(option, path, std::string("cannot read it: ") + std::strerror(errno));
}

void OutputSet::check() const {
  for (const Entry& in : m_inputs) check_input_file(in.option, in.path);
  // Each file output and its temporary name.
  for (const Entry& o : m_files) {
    struct stat st {};
    if (::lstat(o.path.c_str(), &st) == 0) {
      if (!S_ISREG(st.st_mode))
        refuse(o.option, o.path, "is " + kind_of(st) +
                                     "; allowed: a regular file (replaced) or a new name: the output is written "
                                     "beside it and renamed over it when complete");
      // Read-only by its mode (root's access() would say writable).
      if (!m_force && ((st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0 || ::access(o.path.c_str(), W_OK) != 0))
        refuse(o.option, o.path, "is a read-only file; allowed: a writable file or a new name (--force replaces it)");
    }
    const std::string tmp = temp_name(o.path);
    if (::lstat(tmp.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
      refuse(o.option, o.path, "its temporary file '" + echo_value(tmp) + "' exists and is " + kind_of(st) +
                                   "; remove it or choose another name");
    const std::string d = fs::path(o.path).parent_path().string();
    if (!in_dir_output(o.path)) writable_dir(o.option, o.path, d.empty() ? "." : d, false);
  }
  // Each directory output: a directory (or a symlink to one) or a new name; what it will write
  // there, if it exists already, regular files.
  for (const Entry& o : m_dirs) {
    struct stat st {};
    if (::stat(o.path.c_str(), &st) != 0) continue;  // created below
    if (!S_ISDIR(st.st_mode)) refuse(o.option, o.path, "is " + kind_of(st) + "; allowed: a directory or a new name (created)");
    writable_dir(o.option, o.path, o.path, true);
    if (DIR* dp = ::opendir(o.path.c_str())) {
      while (const dirent* e = ::readdir(dp)) {
        const std::string name = e->d_name, p = o.path + "/" + name;
        std::string stem;
        if (!o.writes(name) && !(is_temp(name, stem) && o.writes(stem))) continue;
        struct stat est {};
        if (::lstat(p.c_str(), &est) == 0 && !S_ISREG(est.st_mode)) {
          ::closedir(dp);
          refuse(o.option, o.path, "it holds '" + echo_value(name) + "', " + kind_of(est) +
                                       ", where the run writes a file of that name; remove it or choose another directory");
        }
      }
      ::closedir(dp);
    }
  }
  // Shared paths: every output file and its temporary name against every other's and every
  // input; a directory output's files against every output file and input.
  struct Named { const Entry* e; std::string path; };
  std::vector<Named> written;  // canonical
  for (const Entry& o : m_files) {
    written.push_back({&o, canon(o.path)});
    written.push_back({&o, canon(temp_name(o.path))});
  }
  std::vector<Named> read;
  for (const Entry& in : m_inputs) read.push_back({&in, canon(in.path)});
  for (size_t i = 0; i < written.size(); ++i) {
    for (size_t j = i + 1; j < written.size(); ++j)
      if (written[i].e != written[j].e && written[i].path == written[j].path) {
        if (i % 2 == 0 && j % 2 == 0)
          throw ConfigError(written[i].e->option + " and " + written[j].e->option + " name the same path '" +
                            echo_value(written[i].e->path) + "'; allowed: a different path for each output");
        const Named& f = i % 2 ? written[j] : written[i];  // the one whose own path it is
        const Named& t = i % 2 ? written[i] : written[j];
        throw ConfigError(f.e->option + " '" + echo_value(f.e->path) + "' is the temporary file of " + t.e->option +
                          " '" + echo_value(t.e->path) + "'; allowed: a different path for each output");
      }
    for (const Named& in : read)
      if (written[i].path == in.path)
        throw ConfigError(written[i].e->option + " '" + echo_value(written[i].e->path) + "': " +
                          (i % 2 ? "its temporary file is" : "it is") + " the " + in.e->option + " input '" +
                          echo_value(in.e->path) + "'; allowed: a path that is not an input");
  }
  for (const Entry& d : m_dirs) {
    const std::string dc = canon(d.path);
    for (const Named& w : written)
      if (dir_writes(d.writes, dc, w.path))
        throw ConfigError(w.e->option + " '" + echo_value(w.e->path) + "' is a file " + d.option + " '" +
                          echo_value(d.path) + "' writes; allowed: a path outside the files of the directory outputs");
    for (const Named& in : read)
      if (dir_writes(d.writes, dc, in.path))
        throw ConfigError(d.option + " '" + echo_value(d.path) + "' would write over the " + in.e->option + " input '" +
                          echo_value(in.e->path) + "'; allowed: a directory whose files are not inputs");
  }
  for (const Entry& o : m_dirs) {
    if (!o.create) continue;
    std::error_code ec;
    fs::create_directories(o.path, ec);
    if (ec) refuse(o.option, o.path, "cannot create it: " + ec.message());
    writable_dir(o.option, o.path, o.path, true);
  }
  for (const Entry& o : m_files)
    if (in_dir_output(o.path) && fs::exists(fs::path(o.path).parent_path())) writable_dir(o.option, o.path, fs::path(o.path).parent_path().string(), false);
}

// A file output directly inside a directory output: its directory is made by the run.
bool OutputSet::in_dir_output(const std::string& path) const {
  const std::string parent = canon(fs::path(canon(path)).parent_path().string());
  for (const Entry& d : m_dirs)
    if (canon(d.path) == parent) return true;
  return false;
}

std::FILE* open_tmp_for_writing(const std::string& tmp) {
  // Never through a symlink, never blocking on a FIFO, only into a regular file.
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644);
  if (fd < 0) return nullptr;
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    errno = EINVAL;
    return nullptr;
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  std::FILE* f = ::fdopen(fd, "w");
  if (!f) ::close(fd);
  return f;
}

bool write_file_atomic(const std::string& path, const std::string& text, std::string& error) {
  const std::string tmp = temp_name(path);
  std::FILE* f = open_tmp_for_writing(tmp);
  if (!f) {
    error = "cannot write '" + path + "': " + std::strerror(errno);
    return false;
  }
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0;
  const int err = errno;
  if (std::fclose(f) != 0 || !ok) {
    error = "cannot write '" + path + "': " + std::strerror(ok ? errno : err);
    std::remove(tmp.c_str());
    return false;
  }
  return finish_atomic(tmp, path, "", error);
}

void write_file_atomic(const std::string& path, const std::string& text) {
  std::string err;
  if (!write_file_atomic(path, text, err)) throw std::runtime_error(err);
}

bool finish_atomic(const std::string& tmp, const std::string& path, const std::string& failure,
                   std::string& error) {
  if (!failure.empty()) {
    std::remove(tmp.c_str());
    error = failure;
    return false;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    error = "cannot write '" + path + "': " + std::strerror(errno);
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}

void ignore_sigpipe() { std::signal(SIGPIPE, SIG_IGN); }

bool stdout_ok() {
  std::cout.flush();
  const bool c = static_cast<bool>(std::cout);
  return std::fflush(stdout) == 0 && !std::ferror(stdout) && c;
}

}  // namespace demvp::io
