// Checkpoint and restart (docs/robustness.md). A checkpoint is the whole
// platform's state at a step boundary: the engine (particles with their contact history,
// column boundaries, the next step's boundaries, statistics so far), every module's statistics
// and state (unit busy times and stalls, block-RAM and SRAM-bank counters, bank owners, the PCI
// bus, DMA engines, the host's phases and per-step rows and its interrupt handlers' wake-ups), the
// simulated time, and the effective configuration (its seed is the only random state: nothing is
// drawn after generation).
//
// File layout: "DEMVPCKP", u32 format version, u32 0, u64 payload length, the payload, u64
// FNV-1a hash of everything before it. A file with another magic or version, a wrong length or
// hash, or a payload that does not fit the configuration is refused with a clear error.
#pragma once

#include <cstdint>
#include <string>

#include "top/top.hpp"

namespace demvp {

constexpr uint32_t kCheckpointVersion = 5;  // 2: the exchange counts bus bytes and columns; 3: the boards'
                                            // register files; 4: the FPGA's units in the unit table's order,
                                            // with their count, and one engine per board; 5: the host's
                                            // interrupt handlers (waiting, or the time left of their latency)
                                            // and no domain flags per particle (the movement update derives them)
// The largest payload read_checkpoint accepts, from the checkpoint's own configuration (the
// payload's first field): 1 MiB for the modules' fixed state, the configuration text, and per
// particle (a record with its contact history: 148 bytes
// measured with configs/small.ini, 2,000 and 8,000 particles), per step (a several-board host's
// per-step rows: 41 bytes measured, 4 boards, 2 and 202 steps) and per board (1.6 KB measured),
// each with a margin. An endless or huge file is refused after reading at most that much.
constexpr uint64_t kMaxCheckpointConfigText = 1ull << 20;
constexpr uint64_t kCheckpointBytesPerParticle = 1024;
constexpr uint64_t kCheckpointBytesPerStep = 256;
constexpr uint64_t kCheckpointBytesPerBoard = 1ull << 16;
uint64_t max_checkpoint_payload(const Config& cfg);

struct Checkpoint {
  std::string config_text;  // print_config() of the run's configuration
  std::string config_source;
  int64_t step = 0;         // steps done
  uint64_t time_raw = 0;    // simulated time at the boundary, in units of the time resolution
  double resolution_s = 0;  // the time resolution it was taken with
  std::string state;        // PlatformTop::checkpoint()
};

// The file name of the checkpoint after `step` steps: checkpoint-000000123.ckpt.
std::string checkpoint_name(int64_t step);
// Whether a run from step `start` to `steps` may write the checkpoint called `name` (after a
// step past `start`: periodic or a signal's).
bool checkpoint_written(const std::string& name, int64_t start, int64_t steps);
// The platform's state now (at a step boundary, after `step` steps) as a checkpoint file's bytes.
std::string make_checkpoint(PlatformTop& top, const Config& cfg, int64_t step);
// Reads and checks a checkpoint file. Throws ConfigError naming the file and what is wrong.
Checkpoint read_checkpoint(const std::string& path);
// Loads the state into a platform built from the checkpoint's configuration (before
// sc_start) and tells the host to continue from the checkpoint's step and time.
void restore_checkpoint(PlatformTop& top, const Checkpoint& c, const std::string& path);

}  // namespace demvp
