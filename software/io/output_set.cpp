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
  std::string r = (ec ? a : c).lexically_normal().string();  // a missing part's "." and ".." too
  if (r.size() > 1 && r.back() == '/') r.pop_back();
  return r;
}

bool is_temp(const std::string& name, std::string& stem) {
  const std::string suffix = ".tmp";
  if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return false;
  stem = name.substr(0, name.size() - suffix.size());
  return true;
}

// A file-name pattern as items: a literal character, or a decimal digit once or repeated
// ('#' is a digit followed by any more digits).
struct Item {
  char c = 0;
  bool digit = false, star = false;
};
std::vector<Item> items_of(const std::string& s, bool pattern) {
  std::vector<Item> v;
  for (const char c : s) {
    if (pattern && c == '#') {
      v.push_back({0, true, false});
      v.push_back({0, true, true});
    } else {
      v.push_back({c, false, false});
    }
  }
  return v;
}
bool accepts(const Item& it, char ch) { return it.digit ? (ch >= '0' && ch <= '9') : ch == it.c; }

// The shortest string both item sequences match, by a breadth-first search of their product
// automaton; false when there is none.
bool intersect(const std::vector<Item>& a, const std::vector<Item>& b, std::string& witness) {
  const size_t na = a.size(), nb = b.size(), w = nb + 1;
  std::vector<long> from((na + 1) * w, -2);  // -2 unseen, -1 the start
  std::vector<char> by((na + 1) * w, 0);     // the character that led there (0: an epsilon move)
  std::vector<size_t> queue{0};
  from[0] = -1;
  for (size_t q = 0; q < queue.size(); ++q) {
    const size_t i = queue[q] / w, j = queue[q] % w;
    if (i == na && j == nb) {
      std::string r;
      for (long s = static_cast<long>(queue[q]); from[static_cast<size_t>(s)] != -1; s = from[static_cast<size_t>(s)])
        if (by[static_cast<size_t>(s)]) r.insert(r.begin(), by[static_cast<size_t>(s)]);
      witness = r;
      return true;
    }
    auto go = [&](size_t ni, size_t nj, char ch) {
      const size_t s = ni * w + nj;
      if (from[s] != -2) return;
      from[s] = static_cast<long>(queue[q]);
      by[s] = ch;
      queue.push_back(s);
    };
    if (i < na && a[i].star) go(i + 1, j, 0);
    if (j < nb && b[j].star) go(i, j + 1, 0);
    if (i < na && j < nb) {
      const char ch = !a[i].digit ? a[i].c : !b[j].digit ? b[j].c : '0';
      if (accepts(a[i], ch) && accepts(b[j], ch)) go(a[i].star ? i : i + 1, b[j].star ? j : j + 1, ch);
    }
  }
  return false;
}

// Whether directory output `d` (canonical `dir`) writes canonical path `p` or a folder on its
// path (a file there it will write, or use as a temporary name); `hit` is that file's path.
bool dir_writes(const OutputSet::Entry& d, const std::string& dir, const std::string& p, std::string* hit = nullptr) {
  for (fs::path fp(p); fp.has_parent_path() && fp != fp.parent_path(); fp = fp.parent_path()) {
    if (fp.parent_path().string() != dir) continue;
    const std::string name = fp.filename().string();
    std::string stem;
    if (d.writes(name) || (is_temp(name, stem) && d.writes(stem))) {
      if (hit) *hit = fp.string();
      return true;
    }
  }
  return false;
}

// Whether canonical path `p` is `dir` or lies inside it.
bool is_or_inside(const std::string& p, const std::string& dir) {
  return p == dir || (p.size() > dir.size() && p.compare(0, dir.size(), dir) == 0 && (dir == "/" || p[dir.size()] == '/'));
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
  if (!path.empty()) m_inputs.push_back({option, path, {}, nullptr});
}
void OutputSet::file(const std::string& option, const std::string& path) {
  if (!path.empty()) m_files.push_back({option, path, {}, nullptr});
}
void OutputSet::dir(const std::string& option, const std::string& path, Names names, bool create, Matcher only) {
  if (!path.empty()) m_dirs.push_back({option, path, std::move(names), std::move(only), create, false});
}
void OutputSet::new_dir(const std::string& option, const std::string& path, Names names) {
  if (!path.empty()) m_dirs.push_back({option, path, std::move(names), nullptr, false, true});
}

bool names_match(const Names& names, const std::string& name) {
  std::string w;
  for (const std::string& n : names)
    if (intersect(items_of(n, true), items_of(name, false), w)) return true;
  return false;
}

std::string common_name(const std::string& a, const std::string& b) {
  std::string w;
  return intersect(items_of(a, true), items_of(b, true), w) ? w : std::string();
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
  // Each directory output: a directory (or a symlink to one) or a new name (the nearest folder
  // on its path that exists a writable directory); what it will write there, if it exists
  // already, regular files.
  for (const Entry& o : m_dirs) {
    struct stat st {};
    if (::stat(o.path.c_str(), &st) != 0) {
      // The nearest folder on the path that exists, as the user wrote it ("." for a relative
      // one); a symbolic link to nothing on the way is refused (nothing can be created there).
      auto dangling = [&](const std::string& q) {
        struct stat lst {};
        if (::lstat(q.c_str(), &lst) == 0)
          refuse(o.option, o.path, (q == o.path ? std::string("it") : "'" + echo_value(q) + "' on its path") +
                                       " is a symbolic link to nothing; allowed: a directory or a new name (created)");
      };
      dangling(o.path);
      fs::path p = fs::path(o.path).lexically_normal();
      std::string up;
      do {
        p = p.parent_path();
        up = p.empty() ? "." : p.string();
      } while (::stat(up.c_str(), &st) != 0 && (dangling(up), true) && !p.empty() && p != p.parent_path());
      if (!S_ISDIR(st.st_mode))
        refuse(o.option, o.path, "'" + echo_value(up) + "' on its path is " + kind_of(st) +
                                     ", not a directory; allowed: a directory or a new name (created)");
      if (::access(up.c_str(), W_OK | X_OK) != 0)
        refuse(o.option, o.path, "cannot create it in '" + echo_value(up) + "': " + std::strerror(errno));
      continue;  // created below, or by the executable
    }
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
  std::vector<Named> dirs;  // canonical
  for (const Entry& d : m_dirs) dirs.push_back({&d, canon(d.path)});
  for (const Named& d : dirs) {
    const std::string& dc = d.path;
    std::string hit;
    auto hit_name = [&] { return "'" + echo_value(fs::path(hit).filename().string()) + "'"; };
    // Nothing else lies inside a directory that is the run's alone (created new).
    auto refuse_inside = [&](const Named& x) {
      if (d.e->alone && is_or_inside(x.path, dc))
        throw ConfigError(x.e->option + " '" + echo_value(x.e->path) + "' lies inside " + d.e->option + " '" +
                          echo_value(d.e->path) + "', which this run creates new; allowed: a path outside it");
    };
    for (const Named& w : written) {
      if (is_or_inside(dc, w.path))
        throw ConfigError(w.e->option + " '" + echo_value(w.e->path) + "'" +
                          (w.path == canon(w.e->path) ? std::string(" is")
                                                      : ": its temporary file '" + echo_value(temp_name(w.e->path)) + "' is") +
                          (dc == w.path ? " the directory of " : " on the path of ") + d.e->option + " '" +
                          echo_value(d.e->path) + "'; allowed: a path that is no output directory nor on one's path");
      refuse_inside(w);
      if (dir_writes(*d.e, dc, w.path, &hit))
        throw ConfigError(w.e->option + " '" + echo_value(w.e->path) + "' is " +
                          (hit == w.path ? "a file " : "on the path of " + hit_name() + ", a file ") + d.e->option +
                          " '" + echo_value(d.e->path) + "' writes; allowed: a path outside the files of the directory outputs");
    }
    for (const Named& in : read) {
      refuse_inside(in);
      if (dir_writes(*d.e, dc, in.path, &hit))
        throw ConfigError(d.e->option + " '" + echo_value(d.e->path) + "' would write over the " + in.e->option + " input '" +
                          echo_value(in.e->path) + "'; allowed: a directory whose files are not inputs");
    }
    // Other directory outputs: on a file this one writes, inside it when it is the run's alone,
    // or on the same directory with a file name both could write.
    for (const Named& o : dirs) {
      if (o.e == d.e) continue;
      refuse_inside(o);
      if (dir_writes(*d.e, dc, o.path, &hit))
        throw ConfigError(o.e->option + " '" + echo_value(o.e->path) + "' is " +
                          (hit == o.path ? "a file " : "on the path of " + hit_name() + ", a file ") + d.e->option +
                          " '" + echo_value(d.e->path) + "' writes; allowed: a directory outside the files of the other directory outputs");
      if (o.path != dc || o.e < d.e) continue;  // each pair on one directory once
      for (const std::string& a : d.e->names)
        for (const std::string& b : o.e->names)
          for (const auto& [x, y] : {std::pair<std::string, std::string>{a, b}, {a + ".tmp", b}, {a, b + ".tmp"}}) {
            const std::string both = common_name(x, y);
            if (both.empty()) continue;
            throw ConfigError(d.e->option + " '" + echo_value(d.e->path) + "' and " + o.e->option + " '" +
                              echo_value(o.e->path) + "' are one directory where both can write '" + echo_value(both) +
                              "'; allowed: another directory for one of them (output directories share one only when "
                              "their files cannot clash)");
          }
    }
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
