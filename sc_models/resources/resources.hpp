// Resource model of the DEM accelerator on a Virtex-E: operator counts per
// unit from the paper's Table 4, per-operator slice costs for a w-bit word, block RAM per column
// slot, and the fit against the XCV2000E. Pure C++, header-only (docs/exploration.md states every
// figure and where it comes from).
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "engine/record.hpp"

namespace demvp::resources {

// Operators of one unit. The Table 4 columns are adders..lut; comparators are the contact check
// unit's four bounding-box comparisons (|dx| < 2R, |dy| < 2R as two-sided tests), listed in the
// paper's text (section 4.3.1) but not in Table 4.
struct Operators {
  int adders = 0;
  int subtractors = 0;
  int multipliers = 0;
  int kcms = 0;
  int dividers = 0;
  int luts = 0;
  int comparators = 0;
};

// The paper's Table 4, as data.
inline Operators contact_check_ops() { Operators o; o.adders = 2; o.subtractors = 2; o.comparators = 4; return o; }
inline Operators force_update_ops() {
  Operators o; o.adders = 20; o.multipliers = 10; o.kcms = 8; o.dividers = 1; o.luts = 1; return o;
}
inline Operators movement_update_ops() { Operators o; o.adders = 8; o.kcms = 15; return o; }

// The device: Xilinx Virtex-E data sheet (DS022, XCV2000E row of the family table): 19,200 slices
// (38,400 4-input LUTs, two per slice), 160 block RAMs of 4,096 bits each.
// Clock limits (the design's, at a 16-bit word; clock_limit_hz scales them to other words): the
// paper's 30 MHz system clock for control, contact check, write back and interface units, the
// fastest it states for the design ("the fully systems clock speed of 30 MHz", section 4.3.3), and
// 7.5 MHz for the force update unit, "because of the multipliers" (section 4.3.3), and the
// movement update unit, at the same speed so that its pipeline stays loaded (section 4.3.4).
// The model has no timing of its own: these are the paper's figures, taken as the most this design
// closes at on the XCV2000E (docs/results.md, "The best design that fits").
struct Device {
  std::string name = "XCV2000E";
  int64_t slices = 19200;
  int64_t luts = 38400;
  int64_t brams = 160;
  int64_t bram_bits = 4096;
  double fast_clock_max_hz = 30e6;
  double slow_clock_max_hz = 7.5e6;
};

// The largest clock at a w-bit word, from the limit at 16 bits. Assumption (docs/results.md, "The
// best design that fits"): the paths that set each clock are carry chains whose length grows with
// the word, the contact check unit's w-bit subtract-and-compare (fast clock) and the force update
// unit's w x w array multiplier and w-stage divider (slow clock, section 4.3.3: "because of the
// multipliers"), so the delay grows linearly in w and the limit scales as 16 / w.
inline double clock_limit_hz(double limit_at_16_bits, int word_bits) {
  return limit_at_16_bits * 16.0 / static_cast<double>(word_bits);
}

// A present-day part in the same measures: the Xilinx Virtex UltraScale+ XCVU9P (the FPGA of the
// Alveo U200/U250-class cards). Figures from "DS890, UltraScale Architecture and Product Overview",
// Virtex UltraScale+ FPGA feature summary, VU9P column: 1,182K CLB LUTs (1,182,240, the count
// Vivado's utilisation report gives for xcvu9p), 2,364K CLB flip-flops, 75.9 Mb of block RAM in
// 2,160 RAMB36 blocks of 36 Kb (36,864 bits), 270 Mb of UltraRAM, 6,840 DSP slices.
// Mapping (an approximation): a Virtex-E slice is 2 LUT4 + 2 FF + carry; the model counts LUT4s,
// and one UltraScale+ LUT6 (with its CARRY8 bit) does what one LUT4 (with its carry bit) does, so
// the part's "slices" are its LUTs / 2 = 591,120 Virtex-E-slice equivalents. Its flip-flops (two per
// LUT) do not bind. Not counted, so the fit is conservative: a LUT6 packing two small functions,
// the DSP48E2 slices that would take the multipliers, the UltraRAM that could hold the column
// slots. Block RAM is packed by bits as for the XCV2000E (the 72-bit port width is not modelled).
// Clock limits: an assumption, 10 x the XCV2000E's (300 MHz / 75 MHz at 16 bits), the factor of
// configs/whatif-clocks300.ini: the same logic depth per pipeline stage on a fabric about ten times
// faster. "DS923, Virtex UltraScale+ FPGA Data Sheet: DC and AC Switching Characteristics" gives
// 775 MHz for a fully pipelined DSP48E2 and 410 MHz without its pipeline registers (-2 speed
// grade), so both limits are the design's, not the part's.
inline Device xcvu9p() {
  Device d;
  d.name = "XCVU9P";
  d.luts = 1182240;
  d.slices = d.luts / 2;
  d.brams = 2160;
  d.bram_bits = 36864;
  d.fast_clock_max_hz = 300e6;
  d.slow_clock_max_hz = 75e6;
  return d;
}

// The part table: the paper's XCV2000E (the default) and the present-day XCVU9P.
inline std::vector<Device> parts() { return {Device{}, xcvu9p()}; }

// The part of that name (case-insensitive); false when there is none.
inline bool find_part(const std::string& name, Device& out) {
  auto lower = [](std::string s) {
    for (char& c : s) c = (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
    return s;
  };
  for (const Device& d : parts())
    if (lower(d.name) == lower(name)) {
      out = d;
      return true;
    }
  return false;
}

// Per-operator costs in 4-input LUTs for a w-bit operand (one Virtex-E slice = 2 LUTs + 2 FFs +
// carry logic; results are registered in the same slices, so FFs add no slices). Derived from the
// structure of the operators as the Virtex-E carry chain maps them; see docs/exploration.md.
struct Costs {
  // ripple-carry adder / subtractor / magnitude comparator on the dedicated carry chain: 1 LUT/bit
  static int64_t adder(int w) { return w; }
  static int64_t comparator(int w) { return w; }
  // w x w array multiplier (MULT_AND + carry chain): one LUT per partial-product bit, w^2 LUTs
  static int64_t multiplier(int w) { return int64_t{w} * w; }
  // constant-coefficient multiplier (Chapman's KCM): ceil(w/4) 16-entry tables of (w+4) bits,
  // summed by an adder tree of ceil(w/4)-1 adders of about w+4 bits
  static int64_t kcm(int w) {
    const int64_t t = (w + 3) / 4;
    return t * (w + 4) + (t - 1) * (w + 4);
  }
  // w-bit restoring array divider: w stages of a w-bit subtract-and-select (2 LUTs per bit)
  static int64_t divider(int w) { return 2 * int64_t{w} * w; }
  // the distance look-up table lives in block RAM (see brams); its address logic: w LUTs
  static int64_t lut_logic(int w) { return w; }
  // fixed logic per contact check unit beyond Table 4: pair address counters and candidate
  // registers' enables (2 x 8-bit counters + w-bit slot-index logic)
  static int64_t ccu_glue(int w) { return 16 + w; }
  // control unit FSM, address generation, write-back merge, interface unit and the host
  // registers: an assumed 1,500 slices (3,000 LUTs) at 16 bits, scaled with w
  static int64_t infrastructure(int w) { return 3000 * int64_t{w} / 16; }
};

inline int64_t op_luts(const Operators& o, int w) {
  return (o.adders + o.subtractors) * Costs::adder(w) + o.multipliers * Costs::multiplier(w) +
         o.kcms * Costs::kcm(w) + o.dividers * Costs::divider(w) + o.luts * Costs::lut_logic(w) +
         o.comparators * Costs::comparator(w);
}

inline int64_t ceil_div(int64_t a, int64_t b) { return (a + b - 1) / b; }

// The three datapath units as synthesised (docs/rtl.md): 4-input LUTs (LUT1..LUT4 and INV) of
// rtl/*.v at a 16-bit word, from `make synth` (rtl/synth.sh: Yosys 0.23, synth_xilinx -family
// xcve -flatten -noiopad -nowidelut, at configs/benchmark.ini). rtl/synth.sh fails when the
// synthesis no longer gives these figures (ctest -L synth). The flip-flops (125, 1,875, 602)
// are fewer than the LUTs in every unit, so they sit in the same slices.
struct Synthesised {
  static constexpr int word_bits = 16;
  static constexpr int64_t contact_check_luts = 343;
  static constexpr int64_t force_update_luts = 4924;
  static constexpr int64_t movement_update_luts = 1390;
};

// A unit's LUTs at a w-bit word, calibrated: the synthesised figure at 16 bits, scaled from 16
// to w bits as the operator model (Table 4's operators priced by Costs) scales.
inline int64_t calibrated_luts(int64_t synthesised, const Operators& o, int w) {
  return ceil_div(synthesised * op_luts(o, w), op_luts(o, Synthesised::word_bits));
}

// A design priced: its FPGA settings (fpga.ccus, fpga.word_bits, fpga.bram_capacity,
// fpga.lut_bits, fpga.slots, fpga.slot_policy and fpga.pos_frac_bits, the width of the nearest
// policy's distance field, are what the model reads) and what the configuration does not set.
struct Design {
  FpgaConfig fpga;
  int slots = 6;            // block-RAM column slots
  // Entries of entry_bits_16 * w / 16 bits per particle; 0: as many as the record takes
  // (sc_models/engine/record.hpp, bram_entries_per_particle: 2 for up to six slots, 3 for seven
  // to ten, and 3 for six slots with the nearest policy's distance fields at 16 bits).
  int entries_per_particle = 0;
  int entry_bits_16 = 256;  // one entry at 16-bit words (scales with word_bits)
};

inline bool nearest(const Design& d) { return d.fpga.slot_policy == SlotPolicy::nearest; }
// The nearest policy's distance field per slot (bits; 0 under the others).
inline int distance_bits(const Design& d) {
  return nearest(d) ? hw::slot_distance_bits(d.fpga.pos_frac_bits) : 0;
}
inline int entries_per_particle(const Design& d) {
  return d.entries_per_particle > 0
             ? d.entries_per_particle
             : hw::bram_entries_per_particle(d.fpga.slots, d.fpga.word_bits, distance_bits(d));
}

// What fpga.slot_policy = nearest adds to each contact check unit, in LUTs (docs/hardware-rules.md):
// the distance |dx| + |dy| from the unit's two subtractors needs their absolute values (two w-bit
// conditional negations, one LUT per bit like an adder) and one db-bit adder, db =
// distance_bits(); the farthest of the n slots' distance fields (read with the record) is found by
// a tree of n - 1 db-bit comparators, each with a db-bit multiplexer passing the larger on, and one
// more comparator tells whether the new candidate is nearer: n comparators and n - 1 multiplexers
// (one LUT per bit each; the slot-index bits they carry along are left out). The distance fields
// themselves are block RAM (entries_per_particle).
inline int64_t nearest_policy_luts(const Design& d) {
  if (!nearest(d)) return 0;
  const int64_t db = distance_bits(d), n = d.fpga.slots;
  return 2 * int64_t{d.fpga.word_bits} + db + n * db + (n - 1) * db;
}

struct Estimate {
  int64_t luts = 0;
  int64_t slices = 0;
  int64_t brams = 0;
  int64_t brams_columns = 0;
  int64_t brams_lut = 0;
  int64_t slices_ccus = 0, slices_force = 0, slices_movement = 0, slices_infrastructure = 0;
  bool fits = false;
  double slice_fraction = 0, bram_fraction = 0;
};

inline Estimate estimate(const Design& d, const Device& dev = Device{}) {
  Estimate e;
  const int w = d.fpga.word_bits;
  // The units at their synthesised sizes (Synthesised, calibrated_luts); the contact check
  // unit's pair counters and slot-index logic (ccu_glue) and the slot policy's comparators
  // (nearest_policy_luts) are not in rtl/contact_check_unit.v and stay priced by operator.
  const int64_t ccu = calibrated_luts(Synthesised::contact_check_luts, contact_check_ops(), w) +
                      Costs::ccu_glue(w) + nearest_policy_luts(d);
  const int64_t fu = calibrated_luts(Synthesised::force_update_luts, force_update_ops(), w);
  const int64_t mu = calibrated_luts(Synthesised::movement_update_luts, movement_update_ops(), w);
  const int64_t infra = Costs::infrastructure(w);
  e.slices_ccus = ceil_div(int64_t{d.fpga.ccus} * ccu, 2);
  e.slices_force = ceil_div(fu, 2);
  e.slices_movement = ceil_div(mu, 2);
  e.slices_infrastructure = ceil_div(infra, 2);
  e.luts = int64_t{d.fpga.ccus} * ccu + fu + mu + infra;
  e.slices = e.slices_ccus + e.slices_force + e.slices_movement + e.slices_infrastructure;
  // Column slots: entries_per_particle entries of entry_bits_16 * w / 16 bits per particle. A
  // record of seven or more neighbour slots (or six with distance fields) takes a third entry, so
  // each column slot needs half as many block RAMs again (at 128 particles, 16 bits: 24 instead
  // of 16): the entries stay whole, as the units address a particle's entries by its index.
  const int64_t entry_bits = ceil_div(int64_t{d.entry_bits_16} * w, 16);
  e.brams_columns = int64_t{d.slots} *
                    ceil_div(int64_t{d.fpga.bram_capacity} * entries_per_particle(d) * entry_bits, dev.bram_bits);
  e.brams_lut = ceil_div((int64_t{1} << d.fpga.lut_bits) * w, dev.bram_bits);
  e.brams = e.brams_columns + e.brams_lut;
  e.fits = e.slices <= dev.slices && e.brams <= dev.brams;
  e.slice_fraction = static_cast<double>(e.slices) / static_cast<double>(dev.slices);
  e.bram_fraction = static_cast<double>(e.brams) / static_cast<double>(dev.brams);
  return e;
}

}  // namespace demvp::resources
