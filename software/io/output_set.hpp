// The one output layer of every executable (docs/robustness.md, "Output paths"): the paths a
// run will read and write are declared before anything runs and checked together, and every
// file is written atomically (NAME.tmp beside it, renamed over NAME when complete).
//
// The rules, checked by OutputSet::check():
// - a file output is a regular file (replaced) or a new name, never a symbolic link, FIFO,
//   device, socket or directory; its temporary NAME.tmp likewise; its directory exists and is
//   writable (a missing one is named, never made up); an existing read-only file is refused
//   unless the executable's --force was given;
// - a directory output is a directory or a new name (created with its parents; the nearest
//   existing folder on its path must be a writable directory); the files it will hold are named
//   by patterns (Names), and any of them (or its NAME.tmp) that exists and is not a regular file
//   is refused;
// - two directory outputs may name one directory only when their files cannot clash: no name
//   (or NAME.tmp) matches a pattern of both; no path lies on a file a directory output writes
//   (a file output, an input, another directory output, or one inside such a name);
// - a file output (or its NAME.tmp) is no directory output's path nor a folder on one's path;
// - a new directory output (new_dir: the run folder an executable numbers itself) is the run's
//   alone: no other path is it or lies inside it;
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

// The file names a directory output writes, as patterns: `#` stands for one or more decimal
// digits, every other character for itself ("step_#.vtk", "report.json"). Temporary names
// (NAME.tmp) follow from them.
using Names = std::vector<std::string>;
// Whether `name` matches one of the patterns.
bool names_match(const Names& names, const std::string& name);
// A name both patterns match (the shortest), or "" when none exists.
std::string common_name(const std::string& a, const std::string& b);

class OutputSet {
 public:
  // Narrows a directory output's Names (e.g. only the checkpoints of the steps this run reaches).
  using Matcher = std::function<bool(const std::string& name)>;

  void input(const std::string& option, const std::string& path);
  void file(const std::string& option, const std::string& path);
  // `create`: made (with its parents) by check() once every check has passed; else the
  // executable makes it itself when it starts writing (a missing one is not refused).
  // `only`: of the names that match, those this run writes (null: all).
  void dir(const std::string& option, const std::string& path, Names names, bool create = true,
           Matcher only = nullptr);
  // A folder the executable creates itself after the check, new, with mkdir (a numbered run
  // folder): checked as a directory output it does not create, and no other path may be it or
  // lie inside it.
  void new_dir(const std::string& option, const std::string& path, Names names);
  // Existing read-only outputs are replaced (their directory must still be writable).
  void force(bool on) { m_force = on; }
  // Throws ConfigError on the first violation of the rules above. Creates the directory
  // outputs (and nothing else) once every other check has passed.
  void check() const;

  // A declared path.
  struct Entry {
    std::string option, path;
    Names names;     // directory outputs only
    Matcher only;    // directory outputs only; null: every name of `names`
    bool create = true;
    bool alone = false;  // new_dir
    bool writes(const std::string& name) const { return names_match(names, name) && (!only || only(name)); }
  };

 private:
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
