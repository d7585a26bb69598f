// A dual-port block RAM (section 4.3.8): two users at once, a third waits for a port and the
// wait is booked; ports come back in order; slot assignment and occupancy are timed.
#include "sc_test_main.hpp"

#include "modules/block_ram.hpp"

using namespace demvp::sc;
using sc_core::sc_time;
using sc_core::SC_NS;

struct Bench : sc_core::sc_module {
  SC_HAS_PROCESS(Bench);
  explicit Bench(sc_core::sc_module_name n) : sc_core::sc_module(n), ram("bram0", 128) {
    SC_THREAD(user_a);
    SC_THREAD(user_b);
    SC_THREAD(user_c);
    SC_THREAD(owner);
  }
  // A and B take both ports at t = 0 for 100 ns and 50 ns; C asks at 10 ns and must wait for B.
  void user_a() { ram.acquire(); wait(sc_time(100, SC_NS)); ram.release(); }
  void user_b() { ram.acquire(); wait(sc_time(50, SC_NS)); ram.release(); }
  void user_c() {
    wait(sc_time(10, SC_NS));
    c_wait = ram.acquire();
    c_got = sc_core::sc_time_stamp();
    in_use_with_c = ram.ports_in_use();
    wait(sc_time(20, SC_NS));
    ram.release();
  }
  void owner() {
    ram.assign(7);
    wait(sc_time(200, SC_NS));
    ram.clear();
  }
  BlockRam ram;
  sc_time c_wait, c_got;
  int in_use_with_c = 0;
};

int sc_main(int, char*[]) {
  Bench b("bench");
  sc_core::sc_start(sc_time(300, SC_NS));
  SC_CHECK_EQ(b.c_got, sc_time(50, SC_NS));   // the third user gets B's port when B is done
  SC_CHECK_EQ(b.c_wait, sc_time(40, SC_NS));  // and its wait is what the port cost it
  SC_CHECK_EQ(b.in_use_with_c, 2);            // never more than two ports in use
  SC_CHECK_EQ(b.ram.port_wait(), sc_time(40, SC_NS));
  SC_CHECK_EQ(b.ram.conflicts(), 1u);
  SC_CHECK_EQ(b.ram.ports_in_use(), 0);
  SC_CHECK_EQ(b.ram.occupied_time(), sc_time(200, SC_NS));
  SC_CHECK(b.ram.free());
  SC_CHECK_EQ(b.ram.capacity(), 128);
  return demvp::test::finish("block_ram");
}
