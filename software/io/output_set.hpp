// The one output layer of every executable (docs/robustness.md, "Output paths"): the paths a
// run will read and write are declared before anything runs and checked together, and every
// file is written atomically (NAME.tmp beside it, renamed over NAME when complete).
//
// The rules, checked by OutputSet::check():
// - a file output is a regular file (replaced) or a new name, never a symbolic link, FIFO,
//   device, socket or directory; its temporary NAME.tmp likewise; its directory exists and is
//   writable (a missing one is named, never made up); an existing read-only file is refused
//   unless the executable's --force was given;
// - a directory output is a directory or a new name (created with its parents); the files it
//   will hold are named by a matcher, and any of them (or its NAME.tmp) that exists and is not a
//   regular file is refused;
// - an input is a regular file (a FIFO, device, socket or directory is refused before it is
//   opened, so nothing waits on it);
// - no two outputs, an output and its or another's temporary name, or an output (or a file a
//   directory output will write, temporaries included) and an input share a path.
// Violations are ConfigErrors naming the option and the user's path (exit 2 before the run).
#pragma once

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace demvp::io {

// The temporary name an atomic write of `path` uses.
std::string temp_name(const std::string& path);

class OutputSet {
 public:
  // Whether a directory output writes the file called `name` (no directory part, never a
  // temporary name: those follow).
  using Matcher = std::function<bool(const std::string& name)>;

  void input(const std::string& option, const std::string& path);
  void file(const std::string& option, const std::string& path);
  // `create`: made (with its parents) by check() once every check has passed; else the
  // executable makes it itself when it starts writing (a missing one is not refused).
  void dir(const std::string& option, const std::string& path, Matcher writes, bool create = true);
  // Existing read-only outputs are replaced (their directory must still be writable).
  void force(bool on) { m_force = on; }
  // Throws ConfigError on the first violation of the rules above. Creates the directory
  // outputs (and nothing else) once every other check has passed.
  void check() const;

 private:
  struct Entry {
    std::string option, path;
    Matcher writes;  // directory outputs only
    bool create = true;
  };
  bool in_dir_output(const std::string& path) const;
  std::vector<Entry> m_inputs, m_files, m_dirs;
  bool m_force = false;
};

// A regular file that can be read, checked before it is opened (ConfigError naming the option):
// what load_config_file, read_checkpoint and every executable's own inputs go through.
void check_input_file(const std::string& option, const std::string& path);

// Opens `tmp` for writing as a new or truncated regular file: never through a symlink, never a
// FIFO or device (nullptr with errno set).
std::FILE* open_tmp_for_writing(const std::string& tmp);
// Writes text to path atomically (temp_name(path), then rename). False with `error` (naming
// `path`) on failure; the temporary file is removed.
bool write_file_atomic(const std::string& path, const std::string& text, std::string& error);
// The same, throwing std::runtime_error with the message.
void write_file_atomic(const std::string& path, const std::string& text);
// The last step of every atomic output written to `tmp`: if `failure` is empty the file is
// complete and is renamed to `path`, else (or if the rename fails) `tmp` is removed and `error`
// says why. Returns whether `path` now holds the output.
bool finish_atomic(const std::string& tmp, const std::string& path, const std::string& failure,
                   std::string& error);

// Standard output: SIGPIPE ignored (a reader that closes early makes writes fail with EPIPE
// instead of killing the process, so files are never lost to it), and whether everything written
// to std::cout and stdout so far has reached it (flushed).
void ignore_sigpipe();
bool stdout_ok();

}  // namespace demvp::io
