// The checkpoint archive (sc_models/engine/archive.hpp): one function both writes and reads;
// a round trip gives the values back, a short or corrupted buffer is refused, not read past.
#include <gtest/gtest.h>

#include "engine/archive.hpp"

namespace demvp {
namespace {

struct Thing {
  int32_t a = 0;
  double b = 0;
  std::string s;
  std::vector<uint64_t> v;
  std::map<std::string, int64_t> m;
  std::array<uint16_t, 3> arr{};
  void checkpoint(Archive& ar) { ar & a & b & s & v & m & arr; }
};

TEST(Archive, RoundTrip) {
  Thing t{-7, 0.1, "hello", {1, 2, 3}, {{"x", -1}, {"y", 5}}, {9, 8, 7}};
  Archive w = Archive::saving();
  w & t;
  Thing u;
  Archive r = Archive::loading(w.data());
  r & u;
  EXPECT_TRUE(r.at_end());
  EXPECT_EQ(u.a, -7);
  EXPECT_EQ(u.b, 0.1);
  EXPECT_EQ(u.s, "hello");
  EXPECT_EQ(u.v, t.v);
  EXPECT_EQ(u.m, t.m);
  EXPECT_EQ(u.arr, t.arr);
}

TEST(Archive, TruncatedIsRefused) {
  Thing t{1, 2, "abc", {4, 5}, {}, {}};
  Archive w = Archive::saving();
  w & t;
  for (size_t n = 0; n < w.data().size(); ++n) {
    Archive r = Archive::loading(w.data().substr(0, n));
    Thing u;
    EXPECT_THROW(r & u, ArchiveError) << "prefix of " << n << " bytes";
  }
}

TEST(Archive, HugeCountIsRefusedBeforeAllocating) {
  Archive w = Archive::saving();
  uint64_t n = uint64_t{1} << 60;  // a vector "of 2^60 elements" followed by nothing
  w & n;
  Archive r = Archive::loading(w.data());
  std::vector<uint64_t> v;
  EXPECT_THROW(r & v, ArchiveError);
}

TEST(Archive, ExpectNamesTheMismatch) {
  Archive w = Archive::saving();
  w.expect(int64_t{12}, "columns");
  Archive r = Archive::loading(w.data());
  try {
    r.expect(int64_t{13}, "columns");
    FAIL() << "no error";
  } catch (const ArchiveError& e) {
    EXPECT_NE(std::string(e.what()).find("columns 12 in the checkpoint, 13 here"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace demvp
