// Shared pieces of the SystemC test executables (tests/sc/test_*.cpp, one elaboration each):
// a check tally that makes sc_main return non-zero, and a reusable LT test initiator
// (do_read / do_write through an initiator socket, returning the response status, the delay
// the target annotated and the elapsed simulated time). Include this before any SystemC header.
#pragma once

#ifndef SC_INCLUDE_DYNAMIC_PROCESSES
#define SC_INCLUDE_DYNAMIC_PROCESSES  // sc_spawn for concurrent test threads
#endif

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

namespace demvp::test {

struct Tally {
  int passed = 0;
  int failed = 0;
  int expected_errors = 0;  // SC_ERROR reports a test provoked on purpose
};

inline Tally& tally() {
  static Tally t;
  return t;
}

inline bool check(bool ok, const char* what, const char* file, int line,
                  const std::string& detail = {}) {
  if (ok) {
    ++tally().passed;
  } else {
    ++tally().failed;
    std::cerr << file << ":" << line << ": FAILED at " << sc_core::sc_time_stamp() << ": " << what;
    if (!detail.empty()) std::cerr << " (" << detail << ")";
    std::cerr << "\n";
  }
  return ok;
}

template <typename A, typename B>
bool check_eq(const A& a, const B& b, const char* ea, const char* eb, const char* file, int line) {
  const bool ok = a == b;
  std::ostringstream d;
  if (!ok) d << ea << " = " << a << ", " << eb << " = " << b;
  return check(ok, (std::string(ea) + " == " + eb).c_str(), file, line, d.str());
}

// |a - b| <= tol, for sc_time.
inline bool check_near(const sc_core::sc_time& a, const sc_core::sc_time& b,
                       const sc_core::sc_time& tol, const char* ea, const char* eb,
                       const char* file, int line) {
  const sc_core::sc_time diff = a > b ? a - b : b - a;
  std::ostringstream d;
  d << ea << " = " << a << ", " << eb << " = " << b << ", tolerance " << tol;
  return check(diff <= tol, (std::string(ea) + " ~= " + eb).c_str(), file, line,
               diff <= tol ? std::string() : d.str());
}

// Call at the end of sc_main: prints the tally, fails on failed checks and on SC_ERROR/SC_FATAL
// reports the test did not provoke on purpose.
inline int finish(const char* test_name) {
  const int errors = sc_core::sc_report_handler::get_count(sc_core::SC_ERROR) +
                     sc_core::sc_report_handler::get_count(sc_core::SC_FATAL);
  if (errors != tally().expected_errors) {
    ++tally().failed;
    std::cerr << test_name << ": " << errors << " error reports, expected "
              << tally().expected_errors << "\n";
  }
  std::printf("%s: %d passed, %d failed\n", test_name, tally().passed, tally().failed);
  return tally().failed == 0 ? 0 : 1;
}

// A model's SC_ERROR reports of `msg_type` are displayed and counted instead of thrown, so a test
// can provoke them and check how many there were.
inline void count_errors_of(const char* msg_type) {
  sc_core::sc_report_handler::set_actions(msg_type, sc_core::SC_ERROR,
                                          sc_core::SC_DISPLAY | sc_core::SC_LOG);
}

class TestInitiator : public sc_core::sc_module {
 public:
  struct Result {
    tlm::tlm_response_status status = tlm::TLM_INCOMPLETE_RESPONSE;
    sc_core::sc_time annotated;  // delay the path added to the transport call
    sc_core::sc_time elapsed;    // simulated time from the call until the annotated delay passed
    bool ok() const { return status == tlm::TLM_OK_RESPONSE; }
  };

  tlm_utils::simple_initiator_socket<TestInitiator> i_socket;

  explicit TestInitiator(sc_core::sc_module_name name) : sc_module(name), i_socket("i_socket") {}

  // From an SC_THREAD: one LT transaction, then waits the annotated delay (sync).
  Result do_read(uint64_t addr, void* data, uint64_t len) {
    return transport(tlm::TLM_READ_COMMAND, addr, static_cast<unsigned char*>(data), len);
  }
  Result do_write(uint64_t addr, const void* data, uint64_t len) {
    std::vector<unsigned char> copy(static_cast<const unsigned char*>(data),
                                    static_cast<const unsigned char*>(data) + len);
    return transport(tlm::TLM_WRITE_COMMAND, addr, copy.data(), len);
  }
  // A caller-built payload, starting with local time `offset` (quantum-keeper style).
  Result do_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time offset = sc_core::SC_ZERO_TIME) {
    const sc_core::sc_time t0 = sc_core::sc_time_stamp();
    sc_core::sc_time delay = offset;
    i_socket->b_transport(gp, delay);
    Result r;
    r.status = gp.get_response_status();
    r.annotated = delay;
    sc_core::wait(delay);
    r.elapsed = sc_core::sc_time_stamp() - t0;
    return r;
  }
  unsigned dbg_read(uint64_t addr, void* data, uint64_t len) {
    return debug(tlm::TLM_READ_COMMAND, addr, static_cast<unsigned char*>(data), len);
  }
  unsigned dbg_write(uint64_t addr, const void* data, uint64_t len) {
    std::vector<unsigned char> copy(static_cast<const unsigned char*>(data),
                                    static_cast<const unsigned char*>(data) + len);
    return debug(tlm::TLM_WRITE_COMMAND, addr, copy.data(), len);
  }

 private:
  Result transport(tlm::tlm_command cmd, uint64_t addr, unsigned char* data, uint64_t len) {
    tlm::tlm_generic_payload gp;
    gp.set_command(cmd);
    gp.set_address(addr);
    gp.set_data_ptr(data);
    gp.set_data_length(static_cast<unsigned int>(len));
    gp.set_streaming_width(static_cast<unsigned int>(len));
    gp.set_byte_enable_ptr(nullptr);
    gp.set_dmi_allowed(false);
    gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    return do_transport(gp);
  }
  unsigned debug(tlm::tlm_command cmd, uint64_t addr, unsigned char* data, uint64_t len) {
    tlm::tlm_generic_payload gp;
    gp.set_command(cmd);
    gp.set_address(addr);
    gp.set_data_ptr(data);
    gp.set_data_length(static_cast<unsigned int>(len));
    gp.set_streaming_width(static_cast<unsigned int>(len));
    return i_socket->transport_dbg(gp);
  }
};

// A byte pattern that differs between transfers (seeded) and within one.
inline std::vector<unsigned char> pattern(uint64_t bytes, unsigned seed) {
  std::vector<unsigned char> v(bytes);
  uint32_t x = 2463534242u ^ (seed * 2654435761u);
  for (auto& b : v) {
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    b = static_cast<unsigned char>(x);
  }
  return v;
}

}  // namespace demvp::test

#define SC_CHECK(cond) ::demvp::test::check((cond), #cond, __FILE__, __LINE__)
#define SC_CHECK_EQ(a, b) ::demvp::test::check_eq((a), (b), #a, #b, __FILE__, __LINE__)
#define SC_CHECK_NEAR(a, b, tol) ::demvp::test::check_near((a), (b), (tol), #a, #b, __FILE__, __LINE__)
