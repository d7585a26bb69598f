// The [fpga] section: the FPGA design, its units, clocks, word lengths and schedule (section 4.3).
// The struct: the parameters and their defaults; kFpgaParams: each one's key, unit, range and
// description (config/params/param.hpp).
#pragma once

#include <cstdint>

#include "config/params/param.hpp"

namespace demvp {

enum class OverflowPolicy { drop, abort };
enum class Rounding { zero, nearest, floor };  // movement-update position rounding
// The control unit's column schedule (docs/architecture.md, "The column schedule").
enum class Schedule { paper, dataflow };
// Pairs the contact check unit steps through in a column (section 4.3.2, docs/hardware-rules.md).
enum class CcPairs { ordered, unordered };
// Which neighbour slot a bounding-box candidate takes (section 4.3.2; docs/hardware-rules.md):
// first = the first free one, refused when all are in use; nearest = the same, but a candidate
// finding all in use displaces the farthest pair if it is nearer; sector = the slot of its
// direction sector (six 60-degree sectors), the nearer of two candidates keeping a sector.
enum class SlotPolicy { first, nearest, sector };
// The SRAM record's byte layout (config/record_layout.hpp, docs/record-layout.md): full carries
// every field of the engine's record; paper is the paper's 17 16-bit items (section 6.1).
enum class RecordLayout { full, paper };

struct FpgaConfig {
  int ccus = 4;
  double fast_clock_hz = 30e6;
  double slow_clock_hz = 7.5e6;
  int bram_capacity = 128;
  int col_high = 120;
  int col_low = 60;
  int col_target = 100;
  double col_min_width = 2.0;
  int slots = 6;
  SlotPolicy slot_policy = SlotPolicy::sector;
  OverflowPolicy overflow = OverflowPolicy::drop;
  CcPairs cc_pairs = CcPairs::ordered;
  int word_bits = 16;
  int pos_frac_bits = 10;
  int vel_frac_bits = 18;
  int lut_bits = 10;
  Rounding movement_rounding = Rounding::zero;
  int min_step_lsb = 8;
  int ccu_pipeline_depth = 3;
  int fu_pipeline_depth = 16;
  int mu_pipeline_depth = 8;
  double mu_cycles_per_particle = 6;
  RecordLayout record_layout = RecordLayout::paper;
  int wb_cycles_per_particle = 2;
  Schedule schedule = Schedule::paper;
};

inline constexpr Param<FpgaConfig> kFpgaParams[] = {
    param::integer<&FpgaConfig::ccus>("ccus", "units", 1, 64,
                                      "Contact check units working in parallel (section 4.3.9)."),
    param::number<&FpgaConfig::fast_clock_hz>(
        "fast_clock_hz", "Hz", param::closed(1e3, 1e10),
        "Clock of control, contact check, write back and interface units (30 MHz)."),
    param::number<&FpgaConfig::slow_clock_hz>(
        "slow_clock_hz", "Hz", param::closed(1e3, 1e10),
        "Clock of force update and movement update units (7.5 MHz)."),
    param::integer<&FpgaConfig::bram_capacity>(
        "bram_capacity", "particles", 1, 4096,
        "Particles a block-RAM column slot holds (128 on the XCV2000E); excess is lost."),
    param::integer<&FpgaConfig::col_high>(
        "col_high", "particles", 1, 4096,
        "Adaptive boundary: contract a column above this count (<= bram_capacity)."),
    param::integer<&FpgaConfig::col_low>(
        "col_low", "particles", 0, 4096,
        "Adaptive boundary: expand a column below this count (< col_high)."),
    param::integer<&FpgaConfig::col_target>(
        "col_target", "particles", 1, 4096,
        "Particles per column when the host lays out the columns (col_low..col_high)."),
    param::number<&FpgaConfig::col_min_width>(
        "col_min_width", "diameters", param::closed(1, 1e6),
        "Narrowest column; narrower columns would miss contacts."),
    param::integer<&FpgaConfig::slots>(
        "slots", "contacts", 1, 10,
        "Neighbour slots per particle (the paper: six; the record holds at most ten; seven "
        "or more take a third block-RAM entry per particle, docs/results.md \"Contact slots\")."),
    param::word<&FpgaConfig::slot_policy>(
        "slot_policy", "first nearest sector",
        "The neighbour slot a bounding-box candidate takes (section 4.3.2; "
        "docs/hardware-rules.md): sector = the slot of its direction sector (six 60-degree "
        "sectors; fpga.slots = 6), the nearer of two candidates (by the contact check's "
        "|dx| + |dy|) keeping it and the other refused (counted in slot_overflows); first = "
        "the first free slot, refused when all are in use; nearest = as first, but a "
        "candidate finding all in use takes the slot of the farthest pair if it is nearer "
        "(counted in slot_replacements). first and nearest need fpga.record_layout = full."),
    param::word<&FpgaConfig::overflow>(
        "overflow", "drop abort",
        "Column overflow: drop = lose the excess particles like the hardware (each "
        "counted and reported), abort = stop the run."),
    param::word<&FpgaConfig::cc_pairs>(
        "cc_pairs", "ordered unordered",
        "Pairs a contact check unit steps through in a column of M particles (section "
        "4.3.2: N^2 checks): ordered = every particle against every particle of the "
        "column, itself included, M^2 pairs; unordered = each pair once, M(M-1)/2. Both add the "
        "boundary-strip pairs "
        "with the next column; the physics is the same (docs/hardware-rules.md)."),
    param::integer<&FpgaConfig::word_bits>("word_bits", "bits", 8, 24,
                                           "Datapath word length (16)."),
    param::integer<&FpgaConfig::pos_frac_bits>(
        "pos_frac_bits", "bits", 0, 23,
        "Fraction bits of positions, in diameters (< word_bits; y is stored relative to "
        "mid-height, so the domain height is < 2^(word_bits-pos_frac_bits) diameters)."),
    param::integer<&FpgaConfig::vel_frac_bits>(
        "vel_frac_bits", "bits", 0, 32,
        "Fraction bits of velocities and forces, in diameters per step (may exceed "
        "word_bits, at most word_bits + 8)."),
    param::integer<&FpgaConfig::lut_bits>("lut_bits", "bits", 1, 20,
                                          "Address bits of the distance look-up table."),
    param::word<&FpgaConfig::movement_rounding>(
        "movement_rounding", "zero nearest floor",
        "Rounding of the movement update's position increment."),
    param::integer<&FpgaConfig::min_step_lsb>(
        "min_step_lsb", "LSB", 1, 1024,
        "physics.kn = max: the benchmark speed must advance a disc by at least this many "
        "position LSB per step (1 is the hard limit; docs/fixed-point.md)."),
    param::integer<&FpgaConfig::ccu_pipeline_depth>("ccu_pipeline_depth", "fast cycles", 1, 1024,
                                                    "Contact check pipeline depth."),
    param::integer<&FpgaConfig::fu_pipeline_depth>("fu_pipeline_depth", "slow cycles", 1, 1024,
                                                   "Force update pipeline depth (Fig. 5 stages)."),
    param::integer<&FpgaConfig::mu_pipeline_depth>(
        "mu_pipeline_depth", "slow cycles", 1, 1024,
        "Movement update pipeline depth (Fig. 6 stages)."),
    param::number<&FpgaConfig::mu_cycles_per_particle>(
        "mu_cycles_per_particle", "slow cycles", param::left_open(0, 1e4),
        "Movement update cycles per particle (Eq. 8's 6M term)."),
    param::word<&FpgaConfig::record_layout>(
        "record_layout", "full paper",
        "Byte layout of a particle's record in SRAM, host memory and the edge exchange "
        "(docs/record-layout.md): paper = the paper's 17 16-bit items (34 bytes at 16-bit "
        "words and 6 slots; section 6.1): x, y, theta, vx, vy, omega, a 24-bit id, the "
        "fixed flag and per direction sector the shear force and an 8-bit neighbour tag "
        "(needs fpga.slot_policy = sector); full = every field of the engine's record, "
        "with each neighbour's whole id (68 bytes at the benchmark)."),
    param::integer<&FpgaConfig::wb_cycles_per_particle>(
        "wb_cycles_per_particle", "fast cycles", 1, 1024,
        "Write-back cycles per particle (two 256-bit block-RAM entries)."),
    param::word<&FpgaConfig::schedule>(
        "schedule", "paper dataflow",
        "Column schedule of the control unit: paper = fixed-cycle column periods "
        "(sections 4.3.9, 5.2, Fig. 8): contact check, force update and movement update "
        "on different columns, then the interface unit writes the moved column back and "
        "reads the next one into its slot; a period ends when every unit is done. "
        "dataflow = every unit starts a column as soon as its inputs allow, the interface "
        "streaming beside the others."),
};

}  // namespace demvp
