// dem_platform: one platform simulation. Parses the options, builds the top, sets the global
// quantum once, runs, and writes the report (docs/user-guide.md).
#include <unistd.h>

#include <csignal>

#include <chrono>
#include <filesystem>
#include <functional>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <boost/program_options.hpp>
#include <systemc>
#include <tlm>

#include "bulk_measures.hpp"
#include "checkpoint.hpp"
#include "host/cost_model.hpp"
#include "reference/reference.hpp"
#include "png_output.hpp"
#include "report.hpp"
#include "signal_tracer.hpp"
#include "state_dump.hpp"
#include "timeline_tracer.hpp"
#include "top.hpp"
#include "vcd_tracer.hpp"
#include "vtk_output.hpp"

namespace po = boost::program_options;
using namespace demvp;

namespace {

volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_signal(int sig) { g_signal = sig; }

struct Options {
  std::string config, report, vcd, trace_steps = "0:0", debugger, state_out, vtk_dir;
  std::string checkpoint_dir, restart, timeline, png_dir;
  int64_t vtk_every = 0, checkpoint_every = 0;
  static constexpr int64_t kUnset = INT64_MIN;
  int64_t png_every = kUnset, png_size = 1024;
  double png_speed_max = 0;  // 0: default_speed_max
  std::vector<std::string> sets;
  bool print_config = false, no_software = false, quiet = false, software_on_host = false;
  bool strict = false;
  uint64_t vcd_max_bytes = 256ull << 20, timeline_max_bytes = 256ull << 20;
};

// Progress on a terminal: steps done, simulated time, wall time, estimated time left.
class Progress : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(Progress);
  Progress(sc_core::sc_module_name n, const sc_core::sc_signal<int>& step, int64_t first, int64_t steps)
      : sc_core::sc_module(n), m_step(step), m_first(first), m_steps(steps),
        m_t0(std::chrono::steady_clock::now()) {
    SC_METHOD(tick);
    sensitive << m_step;
    dont_initialize();
  }
  ~Progress() override {
    if (m_printed) std::fprintf(stderr, "\r%78s\r", "");
  }

 private:
  void tick() {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_t0).count();
    if (wall - m_last < 0.5) return;
    m_last = wall;
    const int64_t s = m_step.read();
    const double left = s > m_first ? wall * static_cast<double>(m_steps - s) / static_cast<double>(s - m_first) : 0;
    std::fprintf(stderr, "\rstep %lld/%lld  simulated %.4g s  wall %.1f s  left ~%.0f s   ",
                 static_cast<long long>(s), static_cast<long long>(m_steps),
                 sc_core::sc_time_stamp().to_seconds(), wall, left);
    m_printed = true;
  }
  const sc_core::sc_signal<int>& m_step;
  int64_t m_first, m_steps;  // a restarted run begins at m_first
  std::chrono::steady_clock::time_point m_t0;
  double m_last = 0;
  bool m_printed = false;
};

// Calls `f` with the step count every time one board-0 step ends (one board: the engine's step
// has ended then).
class StepWatcher : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(StepWatcher);
  StepWatcher(sc_core::sc_module_name n, const sc_core::sc_signal<int>& step,
              std::function<void(int64_t)> f)
      : sc_core::sc_module(n), m_step(step), m_f(std::move(f)) {
    SC_METHOD(tick);
    sensitive << m_step;
    dont_initialize();
  }

 private:
  void tick() { m_f(m_step.read()); }
  const sc_core::sc_signal<int>& m_step;
  std::function<void(int64_t)> m_f;
};

// The paper's debugger (section 4.3.10): float reference and platform side by side, per step.
class Debugger {
 public:
  Debugger(const Config& cfg, const Assembly& a, const std::string& csv)
      : m_ref(cfg, a), m_out(csv), m_path(csv) {
    m_out << "step,mean_position_diff_m,max_position_diff_m,mean_velocity_diff_mps,"
             "centroid_diff_m,hw_mean_speed_mps,sw_mean_speed_mps,hw_particles,sw_particles,"
             "hw_kinetic_energy_J,sw_kinetic_energy_J,hw_gyration_radius_m,sw_gyration_radius_m,"
             "hw_centroid_y_m,sw_centroid_y_m,hw_contacts,sw_contacts\n";
  }
  bool ok() const { return static_cast<bool>(m_out); }
  // Flushes and closes the CSV; false if any write failed (a full disk).
  bool close() {
    m_out.flush();
    const bool good = static_cast<bool>(m_out);
    m_out.close();
    return good && !m_out.fail();
  }
  const std::string& path() const { return m_path; }
  void step(int64_t steps_done, const hw::ColumnEngine& e) {
    while (m_ref.steps_done() < steps_done) m_ref.step();
    const Snapshot h = e.snapshot(), s = m_ref.snapshot();
    double sum = 0, mx = 0, vsum = 0, hcx = 0, hcy = 0, scx = 0, scy = 0, hs = 0, ss = 0;
    size_t i = 0, j = 0, n = 0;
    const double m = e.physics().mass;
    BulkSums hb, sb;  // platform / reference, over the particles both hold (platform/bulk_measures.hpp)
    while (i < h.size() && j < s.size()) {  // both ordered by id; lost particles drop out
      if (h.id[i] < s.id[j]) { ++i; continue; }
      if (s.id[j] < h.id[i]) { ++j; continue; }
      const double d = std::hypot(h.x[i] - s.x[j], h.y[i] - s.y[j]);
      sum += d;
      mx = std::max(mx, d);
      vsum += std::hypot(h.vx[i] - s.vx[j], h.vy[i] - s.vy[j]);
      hcx += h.x[i]; hcy += h.y[i]; scx += s.x[j]; scy += s.y[j];
      hs += std::hypot(h.vx[i], h.vy[i]);
      ss += std::hypot(s.vx[j], s.vy[j]);
      hb.add(m, h.x[i], h.y[i], h.vx[i], h.vy[i]);
      sb.add(m, s.x[j], s.y[j], s.vx[j], s.vy[j]);
      ++n; ++i; ++j;
    }
    const double dn = n ? static_cast<double>(n) : 1.0;
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "%lld,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%zu,%zu,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%zu,%zu\n",
                  static_cast<long long>(steps_done), sum / dn, mx, vsum / dn,
                  std::hypot(hcx / dn - scx / dn, hcy / dn - scy / dn), hs / dn, ss / dn, h.size(),
                  s.size(), hb.ke, sb.ke, hb.gyration_radius(), sb.gyration_radius(), hb.centroid_y(),
                  sb.centroid_y(), engine_contacts(e), m_ref.contacts().size());
    m_out << buf;
  }
  const ReferenceSim& reference() const { return m_ref; }

 private:
  ReferenceSim m_ref;
  std::ofstream m_out;
  std::string m_path;
};

int run(const Options& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  Config cfg;
  Checkpoint ckpt;
  if (!opt.restart.empty()) {
    // The configuration comes from the checkpoint; only run.steps may change (to go further).
    if (!opt.config.empty())
      throw ConfigError("--restart takes the configuration from the checkpoint; --config is not allowed with it");
    ckpt = read_checkpoint(opt.restart);
    cfg = parse_config_text(ckpt.config_text, opt.restart);
    cfg.source = ckpt.config_source;
    for (const std::string& s : opt.sets) {
      const size_t eq = s.find('=');
      std::string key = s.substr(0, eq);
      key.erase(0, key.find_first_not_of(" \t"));
      key.erase(key.find_last_not_of(" \t") + 1);
      if (key != "run.steps")
        throw ConfigError("--set '" + s + "' with --restart: allowed: only run.steps (the rest of the "
                          "configuration is the checkpoint's)");
      apply_override(cfg, s);
    }
    if (cfg.run.steps < ckpt.step)
      throw ConfigError("--set run.steps = " + std::to_string(cfg.run.steps) + " with --restart '" + opt.restart +
                        "': allowed: run.steps >= " + std::to_string(ckpt.step) + ", the checkpoint's step");
  } else {
    cfg = opt.config.empty() ? Config{} : load_config_file(opt.config);
    for (const std::string& s : opt.sets) apply_override(cfg, s);
  }
  validate(cfg);
  if (opt.checkpoint_every < 0)
    throw ConfigError("--checkpoint-every " + std::to_string(opt.checkpoint_every) + ": allowed: N >= 1");
  if (opt.checkpoint_every == 0 && !opt.checkpoint_dir.empty())
    throw ConfigError("--checkpoint-dir needs --checkpoint-every N (N >= 1)");
  if (opt.software_on_host && (opt.checkpoint_every > 0 || !opt.restart.empty()))
    throw ConfigError("--software-on-host cannot checkpoint or restart (the host's float reference is not "
                      "part of the platform state)");
  if (opt.print_config) {
    std::cout << print_config(cfg);
    return 0;
  }
  const Assembly assembly = generate(cfg);
  RunInfo info;
  info.config_text = print_config(cfg);
  info.warnings = assembly.warnings;
  if (!opt.quiet) {
    std::cout << "effective configuration:\n" << info.config_text;
    for (const std::string& w : assembly.warnings) std::cerr << "warning: " << w << "\n";
  }
  int64_t first = 0, last = 0;
  if (!opt.vcd.empty() || !opt.timeline.empty()) {
    const size_t colon = opt.trace_steps.find(':');
    try {
      first = std::stoll(opt.trace_steps.substr(0, colon));
      last = colon == std::string::npos ? first : std::stoll(opt.trace_steps.substr(colon + 1));
    } catch (const std::exception&) {
      throw ConfigError("--trace-steps '" + opt.trace_steps + "': allowed: A:B with 0 <= A <= B < run.steps");
    }
    if (first < 0 || last < first || last >= std::max<int64_t>(cfg.run.steps, 1))
      throw ConfigError("--trace-steps '" + opt.trace_steps + "': allowed: A:B with 0 <= A <= B < run.steps = " +
                        std::to_string(cfg.run.steps));
  }

  const bool png_on = opt.png_every != Options::kUnset || !opt.png_dir.empty();
  if (png_on) {
    if (opt.png_every == Options::kUnset) throw ConfigError("--png-dir needs --png-every N (N >= 1)");
    if (opt.png_every < 1)
      throw ConfigError("--png-every " + std::to_string(opt.png_every) + ": allowed: N >= 1 (steps between images)");
    if (opt.png_dir.empty()) throw ConfigError("--png-every needs --png-dir DIR");
    if (opt.png_size < 32 || opt.png_size > 8192)
      throw ConfigError("--png-size " + std::to_string(opt.png_size) +
                        ": allowed: 32 .. 8192 (pixels of the domain's longer side)");
    if (!(opt.png_speed_max >= 0) || !std::isfinite(opt.png_speed_max))
      throw ConfigError("--png-speed-max: allowed: a finite speed > 0 in m/s (0 or absent: automatic)");
  }

  tlm::tlm_global_quantum::instance().set(sc_core::sc_time(1, sc_core::SC_US));
  sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  if (opt.software_on_host && !opt.debugger.empty())
    throw ConfigError("--software-on-host and --debugger exclude each other");
  // SIGINT/SIGTERM: the run stops at the next step boundary, reads back, and writes a report
  // marked incomplete; the exit code says which signal.
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  auto top = std::make_unique<PlatformTop>("top", cfg, assembly, !opt.debugger.empty(),
                                           opt.software_on_host, [] { return g_signal != 0; });
  const int64_t start_step = opt.restart.empty() ? 0 : ckpt.step;
  // Before a restart's state is loaded: the engine holds the generated assembly, the run's start.
  info.energy_at_start = mechanical_energy(top->engine());
  if (!opt.restart.empty()) {
    restore_checkpoint(*top, ckpt, opt.restart);
    if (!opt.quiet) std::cout << "restarting from " << opt.restart << " at step " << ckpt.step << "\n";
  }
  // Checkpoints: every N steps, and when a signal stops the run (into --checkpoint-dir, or the
  // current directory). A write error stops the simulation with a clear error.
  const std::string ckpt_dir = opt.checkpoint_dir.empty() ? "." : opt.checkpoint_dir;
  if (!opt.checkpoint_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(opt.checkpoint_dir, ec);
    if (ec) throw ConfigError("--checkpoint-dir '" + opt.checkpoint_dir + "': " + ec.message());
  }
  std::string ckpt_error, ckpt_last;
  if (!opt.software_on_host) {
    top->set_boundary_hook([&](int64_t steps, bool stopping) {
      const bool periodic = opt.checkpoint_every > 0 && steps % opt.checkpoint_every == 0;
      if (!periodic && !stopping) return;
      const std::string path = ckpt_dir + "/" + checkpoint_name(steps);
      std::string err;
      if (!write_file_atomic(path, make_checkpoint(*top, cfg, steps), err)) {
        ckpt_error = "checkpoint after step " + std::to_string(steps) + ": " + err;
        if (!stopping) sc_core::sc_stop();  // a signal's stop still writes the report
        return;
      }
      ckpt_last = path;
    });
  }
  std::unique_ptr<VcdTracer> vcd;
  if (!opt.vcd.empty()) {
    vcd = std::make_unique<VcdTracer>("vcd", opt.vcd, first, last, opt.vcd_max_bytes);
    trace_platform(*top, *vcd, 1);  // board 0, as before the timeline existed
  }
  std::unique_ptr<TimelineTracer> timeline;
  if (!opt.timeline.empty()) {
    timeline = std::make_unique<TimelineTracer>("timeline", opt.timeline, first, last, opt.timeline_max_bytes);
    trace_platform(*top, *timeline, top->boards());
  }
  std::unique_ptr<VtkOutput> vtk;
  std::unique_ptr<StepWatcher> vtk_watch;
  if (opt.vtk_every > 0 || !opt.vtk_dir.empty()) {
    if (opt.vtk_every < 1 || opt.vtk_dir.empty())
      throw ConfigError("--vtk-every N and --vtk-dir DIR go together; allowed: N >= 1");
    std::error_code ec;
    std::filesystem::create_directories(opt.vtk_dir, ec);
    if (ec) throw ConfigError("--vtk-dir '" + opt.vtk_dir + "': " + ec.message());
    vtk = std::make_unique<VtkOutput>(opt.vtk_dir, opt.vtk_every);
    vtk->maybe_write(top->engine(), start_step);
    if (cfg.platform.boards > 1) {
      auto previous = top->host().on_step;
      top->host().on_step = [&, previous](int64_t s) {
        if (previous) previous(s);
        vtk->maybe_write(top->engine(), s);
      };
    } else {
      vtk_watch = std::make_unique<StepWatcher>("vtk_watch", top->board(0).control().s_step,
                                                [&](int64_t s) { vtk->maybe_write(top->engine(), s); });
    }
  }
  std::unique_ptr<Progress> progress;
  if (isatty(STDERR_FILENO) && !opt.quiet)
    progress = std::make_unique<Progress>("progress", top->board(0).control().s_step, start_step,
                                          cfg.run.steps);
  std::unique_ptr<Debugger> dbg;
  if (!opt.debugger.empty()) {
    dbg = std::make_unique<Debugger>(cfg, assembly, opt.debugger + ".tmp");
    if (!dbg->ok()) throw ConfigError("--debugger: cannot write '" + opt.debugger + ".tmp'");
    // The reference's particles and contacts go beside the platform's (--vtk-dir).
    if (vtk && start_step == 0) vtk->maybe_write_reference(dbg->reference(), 0);
    auto previous = top->host().on_step;  // keep --vtk-every's hook (several boards)
    top->host().on_step = [&, previous](int64_t s) {
      if (previous) previous(s);
      dbg->step(s, top->engine());
      if (vtk) vtk->maybe_write_reference(dbg->reference(), s);
    };
  }
  // After the debugger's hook: the reference has reached the step when the image is drawn.
  std::unique_ptr<PngOutput> png;
  std::unique_ptr<StepWatcher> png_watch;
  if (png_on) {
    std::error_code ec;
    std::filesystem::create_directories(opt.png_dir, ec);
    if (ec) throw ConfigError("--png-dir '" + opt.png_dir + "': " + ec.message());
    PngStyle style;
    style.size_px = static_cast<int>(opt.png_size);
    style.speed_max = opt.png_speed_max > 0 ? opt.png_speed_max
                                            : default_speed_max(top->engine().snapshot(), top->engine().physics());
    png = std::make_unique<PngOutput>(opt.png_dir, opt.png_every, style);
    auto draw = [&](int64_t s) {
      if (!dbg || !png->due(s)) return png->maybe_write(top->engine(), s);
      const Snapshot ref = dbg->reference().snapshot();
      png->maybe_write(top->engine(), s, &ref);
    };
    if (start_step == 0) draw(0);
    else png->maybe_write(top->engine(), start_step);  // a restart: the reference is not there yet
    if (cfg.platform.boards > 1 || dbg) {
      auto previous = top->host().on_step;
      top->host().on_step = [draw, previous](int64_t s) {
        if (previous) previous(s);
        draw(s);
      };
    } else {
      png_watch = std::make_unique<StepWatcher>("png_watch", top->board(0).control().s_step, draw);
    }
  }

  sc_core::sc_start();
  progress.reset();
  if (!ckpt_error.empty() && g_signal == 0) throw std::runtime_error(ckpt_error);
  if (!top->host().finished()) throw std::runtime_error("the simulation stopped before the host finished");
  std::string err;
  if (vcd && !vcd->finish(err)) throw std::runtime_error(err);
  if (timeline && !timeline->finish(err)) throw std::runtime_error(err);
  if (dbg) {
    const std::string tmp = dbg->path();
    const bool written = dbg->close();
    dbg.reset();
    const std::string failure = written ? "" : "cannot write the debugger CSV '" + tmp + "' (disk full?)";
    if (!finish_atomic(tmp, opt.debugger, failure, err)) throw std::runtime_error(err);
  }
  if (vtk) vtk->finish();
  if (!opt.state_out.empty() && !write_file_atomic(opt.state_out, dump_state(top->engine()), err))
    throw std::runtime_error(err);
  // Stopped early by a signal: the report says so (steps done < run.steps).
  info.complete = top->board(0).control().steps_done() >= cfg.run.steps || opt.software_on_host;
  if (opt.software_on_host) {
    info.software_run = true;
    info.software_counts = top->host().software()->counts();
    info.software_time_s = top->host().phases().total.to_seconds();
  } else if (!opt.no_software && g_signal == 0) {
    ReferenceSim ref(cfg, assembly);
    ref.run(cfg.run.steps);
    info.software_run = true;
    info.software_counts = ref.counts();
    info.software_time_s = HostCostModel(cfg.host).seconds(ref.counts());
  }
  info.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const Json report = make_report(*top, info);
  if (!opt.quiet) std::cout << summary_text(report);
  if (!opt.report.empty() && !write_file_atomic(opt.report, report.dump(), err))
    throw std::runtime_error(err);
  if (g_signal != 0) {
    if (!ckpt_error.empty()) std::cerr << "dem_platform: error: " << ckpt_error << "\n";
    std::cerr << "dem_platform: stopped by signal " << g_signal << " after "
              << report.at("steps").integer() << " of " << cfg.run.steps << " steps"
              << (info.complete ? "" : "; the report is marked incomplete")
              << (ckpt_last.empty() ? "" : "; checkpoint " + ckpt_last + " (continue with --restart)") << "\n";
    return 128 + g_signal;
  }
  if (opt.strict) {
    const hw::EngineStats& s = top->engine().stats();
    if (!s.lost.empty() || s.slot_overflows || s.saturations.total() || s.ref_aliases ||
        s.domain_exits || s.position_clamps || s.missed_contact_steps) {
      std::cerr << "dem_platform: --strict: the hardware would have hidden " << s.lost.size()
                << " lost particles, " << s.slot_overflows << " contact-slot overflows, "
                << s.saturations.total() << " saturations, " << s.ref_aliases
                << " reference aliases, " << s.domain_exits << " domain exits, "
                << s.position_clamps << " position clamps, " << s.missed_contact_steps
                << " steps with overlaps but no contacts found\n";
      return 3;
    }
  }
  return 0;
}

}  // namespace

int sc_main(int argc, char* argv[]) {
  Options opt;
  po::options_description desc("dem_platform: simulate the DEM accelerator platform");
  desc.add_options()("help,h", "this help")
      ("config", po::value(&opt.config), "initialisation file (INI); defaults if omitted")
      ("set", po::value(&opt.sets)->composing(), "override section.key=value (repeatable)")
      ("print-config", po::bool_switch(&opt.print_config), "print the resolved configuration and exit")
      ("report", po::value(&opt.report), "write the JSON report to this file")
      ("vcd", po::value(&opt.vcd), "write a VCD trace of the --trace-steps window")
      ("trace-steps", po::value(&opt.trace_steps), "A:B, the steps to trace (default 0:0, the first)")
      ("vcd-max-bytes", po::value(&opt.vcd_max_bytes), "refuse a VCD larger than this (default 256 MiB)")
      ("timeline", po::value(&opt.timeline),
       "write a Chrome trace-event JSON (Perfetto UI) of the --trace-steps window, every board")
      ("timeline-max-bytes", po::value(&opt.timeline_max_bytes),
       "refuse a timeline larger than this (default 256 MiB)")
      ("debugger", po::value(&opt.debugger), "run the float reference side by side; per-step CSV to this file")
      ("state-out", po::value(&opt.state_out), "write the final particle state (text) to this file")
      ("vtk-every", po::value(&opt.vtk_every), "write particles for ParaView every N steps (with --vtk-dir)")
      ("vtk-dir", po::value(&opt.vtk_dir),
       "directory of the VTK particle and contact files and their .pvd collections (created); "
       "with --debugger also the float reference's")
      ("checkpoint-every", po::value(&opt.checkpoint_every),
       "write a checkpoint every N steps (into --checkpoint-dir)")
      ("checkpoint-dir", po::value(&opt.checkpoint_dir),
       "directory of the checkpoints (created; default: the current directory, for a signal's)")
      ("restart", po::value(&opt.restart),
       "continue the run saved in this checkpoint (its configuration; --set run.steps=N to go further)")
      ("png-every", po::value(&opt.png_every), "draw the assembly to PNG every N steps and at step 0 (with --png-dir)")
      ("png-dir", po::value(&opt.png_dir), "directory of the step_NNNNNNNN.png images (created)")
      ("png-size", po::value(&opt.png_size), "PNG: pixels of the domain's longer side (32 .. 8192, default 1024)")
      ("png-speed-max", po::value(&opt.png_speed_max),
       "PNG: m/s at the top of the colour scale (default: the fastest disc at step 0)")
      ("no-software", po::bool_switch(&opt.no_software), "skip the software reference (no speedup)")
      ("software-on-host", po::bool_switch(&opt.software_on_host),
       "the host runs the float reference instead of the boards (simulated time = cost model)")
      ("strict", po::bool_switch(&opt.strict),
       "exit 3 if the hardware would hide a failure: lost particles, slot overflows, saturations, "
       "reference aliases, domain exits, position clamps, steps with overlaps but no contacts")
      ("quiet,q", po::bool_switch(&opt.quiet), "print nothing but errors");
  try {
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, desc), vm);
    if (vm.count("help")) {
      std::cout << desc << "\n";
      return 0;
    }
    po::notify(vm);
    return run(opt);
  } catch (const po::error& e) {
    std::cerr << "dem_platform: " << e.what() << "\n" << desc << "\n";
    return 2;
  } catch (const ConfigError& e) {
    std::cerr << "dem_platform: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "dem_platform: error: " << e.what() << "\n";
    return 1;
  }
}
